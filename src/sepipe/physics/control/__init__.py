"""The controlled anchor or counterweight winch: actuator, compiled kernel, closed loop, climbers on a controlled ribbon."""
