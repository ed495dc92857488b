"""Sessions and vibrometer files on disk (the submodules import what they need; this one nothing)."""

#: Chunk compressions a recording may use (MCAP's own; rosbag2, rosbags and Foxglove read both).
COMPRESSIONS = ("none", "zstd", "lz4")
