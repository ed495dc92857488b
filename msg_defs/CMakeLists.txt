cmake_minimum_required(VERSION 3.16)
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
function(granchain_fix_wheel_python_includes)
  foreach(dep ${ARGN})
    set(tgt "${dep}::${dep}__rosidl_generator_py")
    if(TARGET ${tgt})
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
granchain_fix_wheel_python_includes(std_msgs builtin_interfaces service_msgs type_description_interfaces)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/WaveformBlock.msg"
  DEPENDENCIES std_msgs builtin_interfaces
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
