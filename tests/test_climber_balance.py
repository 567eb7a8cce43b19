"""The counterweight increment that balances a climber (sepipe.analysis.climber_balance) against eq. 4.5."""
import numpy as np
import pytest

from sepipe.analysis.climber_balance import balance_table


@pytest.fixture(scope="module")
def table():
    # FEM, 200 elements: within 0.1 % of 500 elements here (the rule uses 500); N = 5 modes are 17 % off at
    # 2000 km, where the point load sits close to the anchor
    return balance_table(["constants=consistent", "model.method=fem", "model.n_elements=200"],
                         [2000.0, 20000.0, 34000.0, 50000.0, 90000.0])


def test_rigid_balance_holds_above_geo_and_overestimates_below(table):
    # Above GEO the ribbon between station and climber is all the elastic model adds: the rigid balance
    # (eq. 4.5 solved) is within 3 % of the elastic answer (measured 0.3-2.1 % at 50000 and 90000 km).
    up = table[table["on"] == "upper ribbon"]
    np.testing.assert_allclose(up["ratio_eq_4_5"], up["ratio_elastic"], rtol=0.03)
    # Below GEO the ground anchor carries part of the climber's weight: the rigid balance overestimates
    # (measured factor 6.0 at d_e = 2000 km, 1.43 at 20000 km).
    low = table[table["on"] == "lower ribbon"]
    assert (low["ratio_eq_4_5"] > low["ratio_elastic"]).all()
    assert float(low["ratio_eq_4_5"].iloc[0] / low["ratio_elastic"].iloc[0]) > 5.0


def test_signs_and_the_station_shift(table):
    # a climber below GEO pulls the station down and needs more counterweight; above, the opposite
    below = table["altitude_km"] < 35863.0
    assert (table.loc[below, "station_shift_per_tonne_km"] < 0).all()
    assert (table.loc[~below, "station_shift_per_tonne_km"] > 0).all()
    assert (np.sign(table["ratio_elastic"]) == np.where(below, 1, -1)).all()
    # the 20000 km, 1000 kg climber of thesis 4.5 moves the station's equilibrium by -1.690 km (FEM 200;
    # the N = 5 assumed modes give -1.659 km)
    assert float(table.loc[table["position_km"] == 20000.0, "station_shift_per_tonne_km"].iloc[0]) == \
        pytest.approx(-1.690, abs=0.002)
