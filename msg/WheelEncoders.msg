# Cumulative tick counts of the two drive-wheel encoders, as read from the counter hardware.
# Counters wrap at 2^counter_bits (the odometry's `counter_bits` parameter, default 32);
# consumers must difference them modulo that width, never as plain integers.
Header header
int32 left_ticks
int32 right_ticks
uint32 ticks_per_revolution
