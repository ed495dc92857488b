<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>granchain_ros</name>
  <version>0.1.0</version>
  <description>Digital twin of an ultrasonic granular-chain rig: horn, chain of spheres, laser vibrometer.</description>
  <maintainer email="granchain@example.org">granchain developers</maintainer>
  <license>Apache-2.0</license>

  <!-- ROS packages granchain_ros imports (tests/test_packaging.py holds this list to the imports) -->
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>granchain_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <!-- used but not imported: session files carry std_msgs/msg/Header.msg (io/sessions/schemas.py reads it) -->
  <exec_depend>std_msgs</exec_depend>
  <!-- used but not imported: launch/*.launch.yaml run under `ros2 launch` on a full ROS install -->
  <exec_depend>ros2launch</exec_depend>
  <!-- Python libraries that have rosdep keys; the rest come pinned from requirements.txt -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-h5py</exec_depend>
  <!-- foxglove-sdk (the Foxglove WebSocket server of granchain run, replay and ingest) has no rosdep key: pip -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
