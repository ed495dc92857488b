"""granchain: digital twin of an ultrasonic granular-chain test rig (Yang, Hutchins et al. 2016)."""

__version__ = "0.1.0"
