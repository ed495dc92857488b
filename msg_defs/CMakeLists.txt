cmake_minimum_required(VERSION 3.21)
project(granchain_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)

# The PyPI ROS wheels were built on a manylinux machine: their imported
# `<pkg>::<pkg>__rosidl_generator_py` targets list that machine's
# /opt/python/cp311-cp311/include/python3.11 (and its numpy include directory)
# as include directories, which do not exist here and make configure fail.
# Point those entries at this interpreter's directories instead.
# Run after rosidl_generate_interfaces: it finds further packages (service_msgs, ...) itself.
function(granchain_fix_wheel_python_includes)
  get_directory_property(imported IMPORTED_TARGETS)
  foreach(tgt ${imported})
    if(tgt MATCHES "__rosidl_generator_py$")
      get_target_property(dirs ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
      if(dirs)
        set(fixed "")
        foreach(d ${dirs})
          if(d MATCHES "^/opt/python/.*/numpy/.*include")
            list(APPEND fixed "${Python3_NumPy_INCLUDE_DIRS}")
          elseif(d MATCHES "^/opt/python/.*/include/python")
            list(APPEND fixed "${Python3_INCLUDE_DIRS}")
          else()
            list(APPEND fixed "${d}")
          endif()
        endforeach()
        set_target_properties(${tgt} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${fixed}")
      endif()
    endif()
  endforeach()
endfunction()

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/WaveformBlock.msg"
  "msg/ToneBurst.msg"
  "msg/TipMotion.msg"
  "msg/DriveSchedule.msg"
  "msg/ChainState.msg"
  "msg/Spectrum.msg"
  "srv/FireBurst.srv"
  DEPENDENCIES std_msgs builtin_interfaces
)
granchain_fix_wheel_python_includes()

ament_export_dependencies(rosidl_default_runtime)
ament_package()
