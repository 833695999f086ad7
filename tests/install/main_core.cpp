// Uses the installed casadyn::core: reads a one-link robot.
#include <casadyn/urdf/urdf.hpp>

#include <iostream>

int main() {
  const casadyn::urdf::Robot robot = casadyn::urdf::read_string(
      R"(<robot name="one"><link name="base"><inertial><mass value="1"/>)"
      R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>)");
  if (robot.name != "one") {
    std::cerr << "consumer_core: robot name '" << robot.name << "'\n";
    return 1;
  }
  std::cout << "consumer_core: read robot " << robot.name << "\n";
  return 0;
}
