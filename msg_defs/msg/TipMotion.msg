# A block of the horn tip's motion, sampled at the chain integrator's time step.
#
# Blocks follow each other without gaps: `first_step` of block k+1 is
# first_step + len(displacement) of block k, and `sequence` counts up by one.

# header.stamp: simulated time of the first sample (first_step / sample_rate).
std_msgs/Header header

# Block number on this topic, starting at 0.
uint64 sequence

# Integration step of the first sample (step n is at time n / sample_rate).
uint64 first_step

# Samples per second [Hz]: 1 / the chain's time step.
float64 sample_rate

# Tip displacement towards the chain [m].
float64[] displacement

# Tip velocity [m/s].
float64[] velocity
