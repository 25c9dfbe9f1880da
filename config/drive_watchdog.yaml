# The drive watchdog (launch/drive_watchdog.launch): the drive gets the controller's cmd_vel
# while it is fresh, zero after `timeout` of silence (a crashed manager, a blocked controller).
timeout: 0.2           # s without a command: zero to the drive
future_tolerance: 0.05 # s: a command received "after" now (time went back) is stale
rate: 50.0             # Hz: the drive is sent the current command this often
