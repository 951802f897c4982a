# The interface package of mp3_stability (docs/contracts.md, "Interfaces"), built by colcon with
# the rosidl generators of the pinned PyPI ROS wheels (`make build`): C, C++ and Python code and
# the Fast DDS and introspection typesupports.
cmake_minimum_required(VERSION 3.16)
project(mp3_stability_interfaces NONE)
enable_language(C CXX)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  msg/Eigenvalue.msg
  msg/SteadyState.msg
  msg/ModalAnalysis.msg
  srv/Linearize.srv
  DEPENDENCIES std_msgs
)

# The PyPI wheels' exported Python-generator targets name the include directories of the
# machine that built them (/opt/python/cp311-cp311/...), which CMake refuses as non-existent.
# Point them at this interpreter's Python and NumPy headers instead.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
get_directory_property(imported_targets IMPORTED_TARGETS)
foreach(target IN LISTS imported_targets)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs AND "${dirs}" MATCHES "/opt/python/")
    set(kept ${Python3_INCLUDE_DIRS} ${Python3_NumPy_INCLUDE_DIRS})
    foreach(dir IN LISTS dirs)
      if(EXISTS "${dir}")
        list(APPEND kept "${dir}")
      endif()
    endforeach()
    set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${kept}")
  endif()
endforeach()

ament_export_dependencies(rosidl_default_runtime)
ament_package()
