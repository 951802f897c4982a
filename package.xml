<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>mp3_stability</name>
  <version>0.1.0</version>
  <description>
    Simulation and stability analysis of tilting three-wheeled motorcycles (Piaggio MP3 kind)
    compared with a similar two-wheeler: Lagrangian multibody models in CasADi, Magic Formula
    tyres, steady states, linearization, modal analysis, and ROS 2 nodes with MCAP logging.
  </description>
  <maintainer email="maintainers@mp3-stability.invalid">mp3_stability maintainers</maintainer>
  <license>Apache-2.0</license>

  <!-- What the code imports (test/test_packaging.py checks every third-party import of the
       cores and nodes against this list). ROS packages by name; Python libraries by rosdep
       key: the rosdistro keys where they exist (python3-numpy, casadi-pip, ...), otherwise a
       python3-NAME-pip key defined in rosdep/mp3_stability.yaml (see docs/architecture.md,
       "Dependencies"). Versions are pinned in requirements.txt. -->
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>casadi-pip</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-mcap-pip</exec_depend>
  <exec_depend>mcap-ros2-support</exec_depend>
  <!-- MCAP chunk compression (ZSTD when writing; LZ4 when reading foreign files) -->
  <exec_depend>python3-zstandard-pip</exec_depend>
  <exec_depend>python3-lz4-pip</exec_depend>
  <!-- the study's HTML report -->
  <exec_depend>python3-markdown-it-py-pip</exec_depend>
  <!-- robustness study; pinned in requirements.txt (SALib has no rosdep key: pip) -->
  <exec_depend>python3-dask</exec_depend>
  <exec_depend>python3-distributed</exec_depend>
  <exec_depend>python3-bokeh</exec_depend>
  <exec_depend>python3-salib-pip</exec_depend>
  <exec_depend>python3-pandas</exec_depend>
  <exec_depend>python3-pyarrow</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <!-- built in the same colcon build: mp3_stability_interfaces/ (typed messages, the
       ~/linearize service) and third_party/tf2_msgs/ (TFMessage, no PyPI wheel exists) -->
  <exec_depend>tf2_msgs</exec_depend>
  <depend>mp3_stability_interfaces</depend>
  <!-- foxglove-sdk (requirements.txt): the foxglove executable's WebSocket server -->
  <exec_depend>python3-foxglove-sdk-pip</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <!-- psutil (requirements.txt): the listening sockets of test_network_exposure -->
  <test_depend>python3-psutil</test_depend>
  <!-- websockets, protobuf (requirements.txt): the Foxglove client of test_foxglove -->
  <test_depend>python3-websockets</test_depend>
  <test_depend>python3-protobuf</test_depend>
  <!-- import-linter (requirements.txt): the layer contracts in .importlinter -->
  <test_depend>python3-import-linter-pip</test_depend>
  <!-- mypy (requirements.txt): the type check of the typed API, test/test_types.py -->
  <test_depend>python3-mypy-pip</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
