// fk_closed.hpp - `kinhls fk --kernel closed`: seed 002's closed form of its 5-joint arm
// (hls/kernels/kh_fp_fk5.h) in a floating-point format, from the floating-point core that
// rtl_gen built for that format (build/gen/fp/<spec>/, a spec with fk5_robot): the manifest gives
// the robot the closed form is for, its constants in the format, and the kernel's variants at
// their IIs (fk5_pipe, fk5_sched, fk5_ii<II>).
#pragma once

#include <string>

#include "kh_fp_fk5.h"
#include "kh_robot.hpp"
#include "variant.hpp"

namespace kh::cli {

// The closed form in format f (ftz off, as every --arith) for robot: cfg for the C model and
// the core's manifest in *core (variant unset). false with a message for the user: no core of
// that format has the closed form in this build, or robot is not the closed form's robot.
bool fk_closed_kernel(const kh_fp_fmt& f, const Robot& robot, const std::string& robot_arg, kh_fp_fk5_cfg& cfg,
                      CoreManifest& core, std::string& error);

}  // namespace kh::cli
