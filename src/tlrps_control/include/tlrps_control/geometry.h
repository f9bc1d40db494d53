// The arm's and the workcell's geometry that TLRPS computes with, from workcell_geometry (below both
// TLRPS and the simulated plant), under TLRPS's own namespace.
#pragma once

#include <workcell_geometry/arm_model.h>
#include <workcell_geometry/kinematics.h>
#include <workcell_geometry/scene.h>

namespace tlrps_control
{
using workcell_geometry::ArmJoint;
using workcell_geometry::ArmModel;
using workcell_geometry::ArmState;
using workcell_geometry::Contact;
using workcell_geometry::IkResult;
using workcell_geometry::Kinematics;
using workcell_geometry::LinkPoses;
using workcell_geometry::LinkShape;
using workcell_geometry::Scene;
using workcell_geometry::symmetries;
using workcell_geometry::TrajectoryPoint;
}  // namespace tlrps_control
