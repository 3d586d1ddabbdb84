// kh_ref_kdl.hpp - a robot (kh::Robot) as an Orocos KDL chain: the second, independent
// double-precision reference beside kh_ref_dh.hpp (tests/robots/test_dh_reference.cpp holds the
// two together; bench/ times both).
#ifndef KH_REF_KDL_HPP
#define KH_REF_KDL_HPP

#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "kh_robot.hpp"

namespace kh {

inline KDL::Frame kdl_frame(const Eigen::Matrix4d &m)
{
    return KDL::Frame(KDL::Rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)),
                      KDL::Vector(m(0, 3), m(1, 3), m(2, 3)));
}

// A KDL segment applies its joint's motion, then its fixed frame. KDL's Segment takes that frame
// relative to the joint at q = 0 (it stores joint.pose(0)^-1 * f_tip), so a KDL joint offset
// would cancel out; the offset goes into the fixed frame instead, where it belongs anyway:
// Rz(q) Rz(offset) = Rz(q + offset), and Rz, Tz commute. Standard DH then fits one segment per
// link: Rz(q) or Tz(q), then Frame::DH = Rz(theta0) Tz(d0) Tx(a) Rx(alpha). A modified link's
// fixed part Rx(alpha) Tx(a) comes before the motion, so it is a segment of its own,
// Frame::DH_Craig1989 = Rx(alpha) Tx(a) Rz(theta0) Tz(d0), followed by the bare joint. Base and
// tool are fixed segments at the ends.
inline KDL::Chain kdl_chain(const kh::Robot &r)
{
    using KDL::Frame;
    using KDL::Joint;
    using KDL::Segment;
    KDL::Chain c;
    c.addSegment(Segment(Joint(Joint::Fixed), kdl_frame(r.base)));
    for (const kh::RobotLink &l : r.links) {
        const Joint moving(l.prismatic ? Joint::TransZ : Joint::RotZ);
        const double theta0 = l.prismatic ? l.theta : l.offset, d0 = l.prismatic ? l.offset : l.d;
        if (r.modified) {
            c.addSegment(Segment(Joint(Joint::Fixed), Frame::DH_Craig1989(l.a, l.alpha, d0, theta0)));
            c.addSegment(Segment(moving, Frame::Identity()));
        } else {
            c.addSegment(Segment(moving, Frame::DH(l.a, l.alpha, d0, theta0)));
        }
    }
    c.addSegment(Segment(Joint(Joint::Fixed), kdl_frame(r.tool)));
    return c;
}

}  // namespace kh

#endif  // KH_REF_KDL_HPP
