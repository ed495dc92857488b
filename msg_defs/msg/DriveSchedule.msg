# The horn's drive as a description: a schedule of bursts whose tip motion the chain evaluates
# in closed form at every integration step (granchain_ros/physics/drive.py, the same numbers as
# the kernels of `granchain simulate`), published in place of sampled tip motion (TipMotion)
# when the drive is the model. One message per change of the schedule; each holds the whole
# schedule (every burst so far), so the newest message alone describes the drive.
#
# The tip displacement [m] at time t [s] is the sum over the bursts b, in the order of the
# arrays (ascending start), of r_b(t - start[b]), each zero outside 0 <= t - start[b] < life[b].
# With tau = t - start[b], w = angular_frequency[b], T = burst_duration[b]:
# - kind KIND_BURST: the tip follows the tone burst, r(tau) = amplitude sin(w tau) for tau < T;
# - kind KIND_RESONATOR: the horn's resonance driven by the burst, starting at rest. For tau < T,
#   r(tau) = (phasor_real sin(w tau) + phasor_imaginary cos(w tau)) plus the damped transient
#   that starts it at rest; for tau >= T the free ring-down
#   e^(-decay_rate (tau - T)) (x_T cos(w_d (tau - T)) + b sin(w_d (tau - T))),
#   w_d = damped_angular_frequency, x_T = end_displacement, b = (v_T + decay_rate x_T) / w_d,
#   v_T = end_velocity. `life` ends when the ring-down envelope has fallen by 2^-80.
# The velocity [m/s] is the time derivative of the same closed form.
# Every array below has one entry per burst (`bursts` entries).

uint8 KIND_BURST=0
uint8 KIND_RESONATOR=1

# header.stamp: the earliest start among the bursts this message adds to the previous schedule
# (simulated time [s]): the drive is unchanged before it.
std_msgs/Header header

# Schedule number on this topic, starting at 0; one per change.
uint64 sequence

# Quality factor of the horn's resonance (inf: no resonance, the tip follows the burst).
float64 q_factor

# Natural frequency of the horn [Hz]; 0: each burst's own carrier frequency (or no resonance).
float64 resonance_frequency

# Number of bursts in the schedule.
uint32 bursts

# Start of each burst: its trigger time [s] (simulated time).
float64[] start

# Time from the start after which the burst contributes nothing [s].
float64[] life

# KIND_BURST or KIND_RESONATOR, per burst.
uint8[] kind

# Tip displacement amplitude the burst asks of the horn [m].
float64[] amplitude

# Carrier angular frequency w = 2 pi f [rad/s].
float64[] angular_frequency

# Length of the tone burst T = cycles / f [s].
float64[] burst_duration

# Resonator: decay rate of the envelope w_r / (2 Q) [1/s] (0 for KIND_BURST).
float64[] decay_rate

# Resonator: damped natural angular frequency w_d [rad/s] (0 for KIND_BURST).
float64[] damped_angular_frequency

# Resonator: the steady-state phasor h of the tip, real part [m] (0 for KIND_BURST).
float64[] phasor_real

# Resonator: the steady-state phasor h of the tip, imaginary part [m] (0 for KIND_BURST).
float64[] phasor_imaginary

# Resonator: tip displacement at the end of the burst (tau = T), where the ring-down starts [m]
# (0 for KIND_BURST).
float64[] end_displacement

# Resonator: tip velocity at the end of the burst (tau = T) [m/s] (0 for KIND_BURST).
float64[] end_velocity
