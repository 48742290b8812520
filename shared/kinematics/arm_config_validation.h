// Semantic checks of config::ArmConfig beyond the schema's bounds: the structure the
// closed-form inverse kinematics relies on, and limits that leave the arm something to do.
#pragma once

#include <string>
#include <vector>

#include "handpick/config/arm.pb.h"
#include "shared/config/config_loader.h"

namespace handpick::kinematics {

// Every semantic problem of `config`, each naming its field as `field_prefix` + ".elbow.a_m"
// etc. and saying what would be accepted; empty when the arm can be modelled.
std::vector<config::ConfigIssue> ValidateArmConfig(const config::ArmConfig& config,
                                                   const std::string& field_prefix = "arm");

}  // namespace handpick::kinematics
