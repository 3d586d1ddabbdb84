// libFuzzer target: the robot-file loader (host/robot/kh_robot.hpp) on any text. A file either
// loads into a chain whose numbers are all finite, or is refused with a RobotError that names the
// origin, the key path and the problem (docs/robot_files.md); nothing else may escape.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kh_robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const kh::Robot r = kh::parse_robot(text, "fuzz.yaml");
        if (r.links.empty()) std::abort();
        for (const kh::RobotLink& l : r.links)
            if (!std::isfinite(l.a) || !std::isfinite(l.alpha) || !std::isfinite(l.d) || !std::isfinite(l.theta) ||
                !std::isfinite(l.offset) ||
                !std::isfinite(l.lo) || !std::isfinite(l.hi) || !(l.lo <= l.hi))
                std::abort();
        if (!std::isfinite(r.reach()) || !r.base.allFinite() || !r.tool.allFinite()) std::abort();
    } catch (const kh::RobotError& e) {
        const std::string w = e.what();
        if (w.rfind("fuzz.yaml: ", 0) != 0 || w.size() <= 11) std::abort();
    }
    return 0;
}
