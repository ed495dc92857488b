from common import *
from scipy.signal import butter, lfilter
rate = 12.5e6; k = 2; fine = 25e6
rig = Rig(spheres=7, damping=0.25, precompression=0.015, q_factor=50.0)
_, tip, out = integrate(rig, 40e-6, fine)
b, a = butter(4, 2e6, fs=fine)
clean = lfilter(b, a, out)[::k]
d = np.loadtxt("c1_12.5_0.csv", delimiter=",", skiprows=1)[:, 2]
n = 291
print("clean signal mean over first 23.3 us: %.3g mm/s, max |v| %.3g mm/s" % (clean[:n].mean()*1e3, abs(clean[:n]).max()*1e3))
print("record mean %.3g mm/s; record minus clean minus offset mean %.3g mm/s" % (d[:n].mean()*1e3, (d[:n]-clean[:n]-2.5e-3).mean()*1e3))
