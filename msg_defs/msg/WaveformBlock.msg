# A block of uniformly sampled waveform samples from one channel.
#
# Blocks on one topic follow each other without gaps: the first sample of block
# k+1 comes 1/sample_rate after the last sample of block k, and `sequence`
# counts up by one, so a jump in `sequence` means blocks were lost.

# Where a block comes from.
string SOURCE_SIMULATED=simulated
string SOURCE_MEASURED=measured
string SOURCE_REPLAYED=replayed

# header.stamp: time of the first sample, in simulated (or recorded) time.
std_msgs/Header header

# Block number on this topic, starting at 0.
uint64 sequence

# Samples per second [Hz].
float64 sample_rate

# Physical quantity of the samples: "velocity", "displacement", "force", "voltage".
string quantity

# SI unit of the samples: "m/s", "m", "N", "V".
string unit

# One of the SOURCE_* constants.
string source

# Where the samples were taken: "horn_tip", "sphere_1" ... "sphere_N", "drive".
string target

# The samples, in `unit`; samples[i] is at header.stamp + i / sample_rate.
float64[] samples
