#include "pdimpact/setup/boundary_condition_input.hpp"

#include <sstream>

#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

input::SchemaPtr boundary_condition_schema() {
  using namespace input;
  const std::string components_doc = "Constrained components: any of x, y, z separated by spaces";
  auto fixed = std::make_shared<Schema>("Holds the chosen displacement components at zero.");
  fixed->text("Components", components_doc, "x y z");
  auto velocity = std::make_shared<Schema>("Prescribes velocity components.");
  velocity->text("Components", components_doc, "x y z")
      .vector("Velocity", units::kVelocity, 3, "Prescribed velocity", "", true)
      .choice("Profile",
              "Ramp: rises linearly over Ramp Time, then holds. Half Sine: v sin(pi t/Duration) "
              "for t < Duration, then zero",
              {"Ramp", "Half Sine"}, "Ramp")
      .quantity("Ramp Time", units::kTime, "Rise time of the Ramp profile", "0 s", non_negative())
      .quantity("Duration", units::kTime, "Length of the Half Sine pulse", "", positive());
  auto initial = std::make_shared<Schema>(
      "Initial velocity field v = Velocity + Velocity Gradient (x - Origin).");
  initial->vector("Velocity", units::kVelocity, 3, "Uniform part", "0 0 0 m/s")
      .vector("Velocity Gradient", units::kStrainRate, 9,
              "dv_i/dx_j row by row (xx xy xz yx ... zz); a skew part is a rigid rotation",
              "0 0 0 0 0 0 0 0 0 1/s")
      .vector("Origin", units::kLength, 3, "Point where the field equals Velocity", "0 0 0 m");
  auto body = std::make_shared<Schema>("Body force density on the set's nodes.");
  body->vector("Force Density", units::kForceDensity, 3, "Force per unit volume", "", true)
      .quantity("Ramp Time", units::kTime, "Linear rise time", "0 s", non_negative());
  auto bc = std::make_shared<Schema>("A boundary condition on a node set.");
  bc->text("Node Set", "Name of the node set (a sublist of Node Sets)", "", true)
      .variant("Type", "Kind of condition",
               {{"Fixed", fixed},
                {"Prescribed Velocity", velocity},
                {"Initial Velocity", initial},
                {"Body Force", body},
                {"No Failure",
                 std::make_shared<Schema>("Bonds with an end in the set never break (coupon tabs); "
                                          "laminate regions")},
                {"Delaminated",
                 std::make_shared<Schema>(
                     "Interply bonds with both ends in the set start broken: a delamination "
                     "present at t = 0 (the insert film of a DCB or ENF specimen); laminate "
                     "regions")}},
               "Fixed");
  return bc;
}

BoundaryCondition read_boundary_condition(const input::Section& s,
                                          const std::vector<NodeSet>& node_sets) {
  BoundaryCondition bc;
  bc.name = s.name();
  std::vector<std::string> names;
  for (const auto& n : node_sets) names.push_back(n.name);
  bc.node_set = s.resolve("Node Set", names, "node set");
  const std::string type = s.text("Type");
  if (type == "Fixed" || type == "Prescribed Velocity") {
    bc.components = {false, false, false};
    std::istringstream in(s.text("Components"));
    std::string c;
    while (in >> c) {
      if (c != "x" && c != "y" && c != "z") {
        s.fail("Components", "'" + c + "' is not a component; expected any of x, y, z");
      }
      bc.components[c[0] - 'x'] = true;
    }
    if (!bc.components[0] && !bc.components[1] && !bc.components[2]) {
      s.fail("Components", "names no component; expected any of x, y, z");
    }
  }
  if (type == "Fixed") {
    bc.type = BoundaryCondition::Type::Fixed;
  } else if (type == "Prescribed Velocity") {
    bc.type = BoundaryCondition::Type::PrescribedVelocity;
    bc.value = s.vector3("Velocity", units::kVelocity);
    bc.profile = s.text("Profile") == "Ramp" ? BoundaryCondition::Profile::Ramp
                                             : BoundaryCondition::Profile::HalfSine;
    bc.ramp_time = s.quantity("Ramp Time", units::kTime);
    if (bc.profile == BoundaryCondition::Profile::HalfSine) {
      if (!s.has("Duration")) s.fail("Duration", "required by Profile 'Half Sine'");
      bc.duration = s.quantity("Duration", units::kTime);
    } else if (s.has("Duration")) {
      s.fail("Duration", "only used by Profile 'Half Sine'");
    }
  } else if (type == "Initial Velocity") {
    bc.type = BoundaryCondition::Type::InitialVelocity;
    bc.value = s.vector3("Velocity", units::kVelocity);
    const auto g = s.vector("Velocity Gradient", units::kStrainRate, 9);
    for (int k = 0; k < 9; ++k) bc.gradient[k] = g[k];
    bc.origin = s.vector3("Origin", units::kLength);
  } else if (type == "Body Force") {
    bc.type = BoundaryCondition::Type::BodyForce;
    bc.value = s.vector3("Force Density", units::kForceDensity);
    bc.ramp_time = s.quantity("Ramp Time", units::kTime);
  } else if (type == "No Failure") {
    bc.type = BoundaryCondition::Type::NoFailure;
  } else {
    bc.type = BoundaryCondition::Type::Delaminated;
  }
  if (comm::max(node_sets[bc.node_set].size()) == 0) {  // each rank may hold part of the set
    s.fail("Node Set", "node set '" + node_sets[bc.node_set].name +
                           "' holds no nodes; check its shape against the regions");
  }
  return bc;
}

}  // namespace pdimpact
