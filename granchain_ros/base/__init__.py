"""The base floor, what every other floor stands on: errors, validated numbers, the environment, text and YAML
input read strictly, atomic outputs and resource limits. It imports nothing of granchain_ros above it (and no
physics)."""
