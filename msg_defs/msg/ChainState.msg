# A block of the chain's state, decimated to the chain's output rate.
#
# For S samples and N spheres the arrays are row-major: displacement[s * N + i]
# is sphere i+1 at sample s. Contacts are numbered 0..N: 0 is horn/sphere 1,
# j is sphere j/sphere j+1, N is sphere N/wall.

# header.stamp: simulated time of the first sample.
std_msgs/Header header

# Block number on this topic, starting at 0.
uint64 sequence

# Integration step of the first sample.
uint64 first_step

# Samples per second of the decimated state [Hz].
float64 sample_rate

# Number of spheres N and of samples S in this block.
uint32 spheres
uint32 samples

# Sphere radius [m] (for drawing the chain).
float64 radius

# Sphere displacements from the (precompressed) rest positions [m], S x N.
float64[] displacement

# Sphere velocities [m/s], S x N.
float64[] velocity

# Contact forces, elastic plus damping [N], S x (N+1); 0 where a contact is open.
float64[] contact_force

# Horn tip displacement [m] and velocity [m/s] at the same samples, S each.
float64[] horn_displacement
float64[] horn_velocity
