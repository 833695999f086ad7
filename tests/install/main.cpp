// Uses the installed casadyn::casadyn: the URDF reader and the CasADi it links.
#include <casadyn/symbolic/version.hpp>
#include <casadyn/urdf/urdf.hpp>

#include <iostream>

int main() {
  const casadyn::urdf::Robot robot = casadyn::urdf::read_string(
      R"(<robot name="one"><link name="base"><inertial><mass value="1"/>)"
      R"(<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>)");
  const std::string casadi = casadyn::casadi_version();
  if (robot.name != "one" || casadi.empty()) {
    std::cerr << "consumer: robot '" << robot.name << "', CasADi '" << casadi << "'\n";
    return 1;
  }
  std::cout << "consumer: casadyn " << casadyn::version << ", CasADi " << casadi << ", robot "
            << robot.name << "\n";
  return 0;
}
