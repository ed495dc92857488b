# The function generator's tone burst: its settings and when it fires.
#
# The drive is u(t) = amplitude * sin(2 pi frequency (t - t_k)) for
# t_k <= t < t_k + cycles / frequency, with trigger times
# t_k = header.stamp + k * repetition_period, k = 0 .. bursts-1.

# header.stamp: simulated time of the first trigger t_0.
std_msgs/Header header

# Counts the bursts the generator has fired (or scheduled), starting at 0.
uint64 burst_index

# Carrier frequency [Hz].
float64 frequency

# Cycles of the carrier in one burst.
uint32 cycles

# Tip displacement amplitude the burst asks of the horn [m].
float64 amplitude

# Time between triggers of a repeating burst [s]; 0 for a single burst.
float64 repetition_period

# Number of bursts in this schedule (1 for a single burst).
uint32 bursts
