<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- The package as colcon and rosdep see it (docs/install.md): a plain CMake package whose
     install is find_package(codrive). Dependencies are rosdep keys of the Debian packages
     scripts/install_deps.sh installs; keep the two in step. -->
<package format="3">
  <name>codrive</name>
  <version>0.1.0</version>
  <description>
    Motion planning and control for autonomous racing: trajectory optimisation, a real-time
    nonlinear MPC in curvilinear coordinates, low-level and motor control, and a four-wheel
    vehicle simulator to run them in closed loop.
  </description>
  <!-- The repository grants no licence (it holds no LICENSE file): the sources are all rights
       reserved until one is chosen; the bundled tracks keep their own (data/tracks/licenses). -->
  <maintainer email="maintainers@codrive.invalid">codrive maintainers</maintainer>
  <license>Proprietary</license>

  <buildtool_depend>cmake</buildtool_depend>
  <buildtool_depend>pkg-config</buildtool_depend>
  <!-- find_package(codrive) finds Ipopt through pkg-config -->
  <buildtool_export_depend>pkg-config</buildtool_export_depend>

  <!-- what the exported targets link publicly: needed to build codrive and to build against it -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <depend>coinor-libipopt-dev</depend>
  <!-- the DDS layer (codrive drive, codrive plant serve; docs/deployment.md): Cyclone DDS, and
       ROS 2's msg2idl for the message types at build time -->
  <depend>cyclonedds</depend>
  <build_depend>rosidl-adapter</build_depend>

  <!-- the command line's parser, compiled into the codrive program -->
  <build_depend>cli11</build_depend>

  <!-- the tests and benchmarks, on by default (-DCODRIVE_BUILD_TESTS=OFF -DCODRIVE_BUILD_BENCH=OFF) -->
  <test_depend>gtest</test_depend>
  <test_depend>gmock</test_depend>
  <test_depend>benchmark</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
