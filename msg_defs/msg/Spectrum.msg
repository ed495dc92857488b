# The paper's amplitude spectrum of a window of one waveform channel, with its lines.

# header.stamp: simulated time of the first sample of the window.
std_msgs/Header header

# The waveform the spectrum was taken of (as in its WaveformBlock messages).
string source
string target
string quantity
string unit

# Window analysed: duration [s], sample rate [Hz] and number of samples.
float64 window_duration
float64 sample_rate
uint32 samples

# Frequencies [Hz] and amplitudes [unit]: the vector magnitude of the two
# Fourier-series coefficients at each frequency.
float64[] frequencies
float64[] amplitudes

# Spectral lines found (ascending frequency) [Hz], [unit].
float64[] line_frequencies
float64[] line_amplitudes

# Lowest line [Hz] (NaN when none), and k when it sits at drive_frequency / k (0: none).
float64 lowest_line
float64 drive_frequency
uint32 locking_order

# Median spacing of the impulses of the train [s] (NaN when fewer than two).
float64 impulse_period
