// test_robot_loader.cpp - the C++ robot-file loader against docs/robot_files.md: each file of
// tests/robots/invalid is rejected with exactly the message its first line states, each valid
// file loads with the values worked out by hand from it, and built-ins are found by name.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "kh_robot.hpp"

namespace {

const std::string kDir = KH_ROBOT_TEST_DIR;
constexpr double kPi = 3.141592653589793;

std::vector<std::string> yaml_files(const std::string &sub)
{
    std::vector<std::string> v;
    for (const auto &e : std::filesystem::directory_iterator(kDir + "/" + sub))
        if (e.path().extension() == ".yaml") v.push_back(e.path().string());
    std::sort(v.begin(), v.end());
    return v;
}

// The file's first line: "# expect: PATH: PROBLEM" (the whole message after "FILE: ") or
// "# expect-prefix: ..." (its start, where the rest is the YAML parser's own wording).
struct Expectation {
    std::string text;
    bool prefix_only = false;
};

Expectation expectation_of(const std::string &path)
{
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    for (const std::string tag : {"# expect: ", "# expect-prefix: "})
        if (line.rfind(tag, 0) == 0) return {line.substr(tag.size()), tag != "# expect: "};
    return {};
}

std::string rejection_of(const std::string &path)
{
    try {
        kh::load_robot_file(path);
    } catch (const kh::RobotError &e) {
        return e.what();
    }
    return "(accepted)";
}

std::string test_name(const testing::TestParamInfo<std::string> &info)
{
    std::string s = std::filesystem::path(info.param).stem().string();
    for (char &c : s)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return s;
}

class InvalidFile : public testing::TestWithParam<std::string> {};

TEST_P(InvalidFile, IsRejectedWithItsDocumentedMessage)
{
    const Expectation x = expectation_of(GetParam());
    ASSERT_FALSE(x.text.empty()) << GetParam() << ": the first line states no expectation";
    const std::string want = GetParam() + ": " + x.text, got = rejection_of(GetParam());
    if (x.prefix_only)
        EXPECT_EQ(got.substr(0, want.size()), want) << "whole message: " << got;
    else
        EXPECT_EQ(got, want);
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidFile, testing::ValuesIn(yaml_files("invalid")), test_name);

// The corpus holds at least one file for every row of the rejection table: each documented
// PROBLEM (the table's placeholders filled in as the files do) appears in some expectation.
TEST(InvalidCorpus, CoversEveryRejectionRowOfTheDocument)
{
    const char *const problems[] = {
        "not valid YAML:", "(top): expected a mapping", ": unknown key", "name: missing", "links: missing",
        "joint: missing", ": expected a number", ": expected a finite number", "name: expected a string",
        "length_unit: expected a string", "name: expected letters, digits, '_' or '-'", "]: expected a mapping",
        "convention: expected one of standard, modified", "angle_unit: expected one of rad, deg",
        "joint: expected one of revolute, prismatic", "links: expected a list of 1 to 8 links",
        ".d: not allowed for a prismatic joint (d = q + offset)",
        ".theta: not allowed for a revolute joint (theta = q + offset)", ".limits: missing",
        ".limits: expected [lower, upper]", ".limits: lower > upper", "tool: expected 4 rows of 4 numbers",
        "base: last row must be 0 0 0 1", "tool: rotation part is not orthonormal with determinant +1"};
    std::vector<std::string> all;
    for (const std::string &f : yaml_files("invalid")) all.push_back(expectation_of(f).text);
    EXPECT_GE(all.size(), 20u);
    for (const std::string p : problems) {
        const bool found = std::any_of(all.begin(), all.end(), [&](const std::string &e) {
            return e.find(p) != std::string::npos;
        });
        EXPECT_TRUE(found) << "no invalid file expects '" << p << "'";
    }
}

// What `a:` reads as, given its YAML text: the value, or the rejection's PROBLEM.
std::string read_a(const std::string &text)
{
    const std::string name = "kh_robot_number_" + std::to_string(::getpid()) + ".yaml";
    const std::string path = (std::filesystem::temp_directory_path() / name).string();
    std::ofstream(path) << "name: n\nlinks: [{joint: revolute, a: " << text << "}]\n";
    std::string read;
    try {
        char b[32];
        std::snprintf(b, sizeof b, "%.17g", kh::load_robot_file(path).links[0].a);
        read = b;
    } catch (const kh::RobotError &e) {
        read = std::string(e.what()).substr(path.size() + 2);
    }
    std::filesystem::remove(path);
    return read;
}

TEST(Numbers, AreTheYaml12CoreSchemaIntsAndFloats)
{
    EXPECT_EQ(read_a("3"), "3");
    EXPECT_EQ(read_a("-0.5"), "-0.5");
    EXPECT_EQ(read_a("1e-3"), "0.001");  // a string in YAML 1.1, a float in 1.2
    EXPECT_EQ(read_a(".5"), "0.5");
    EXPECT_EQ(read_a("+2."), "2");
    EXPECT_EQ(read_a("-1E+2"), "-100");
    EXPECT_EQ(read_a("0x1F"), "31");
    EXPECT_EQ(read_a("0o17"), "15");
    for (const char *s : {"\"1\"", "'1'", "true", "yes", "~", "null", "1_000", "0b101", "1e", ".", "!!str 1", "[1]"})
        EXPECT_EQ(read_a(s), "links[0].a: expected a number") << s;
    for (const char *s : {".inf", "-.Inf", "+.INF", ".nan", ".NaN", "1e999"})
        EXPECT_EQ(read_a(s), "links[0].a: expected a finite number") << s;
}

void expect_identity(const Eigen::Matrix4d &m) { EXPECT_EQ(m, Eigen::Matrix4d::Identity()); }

TEST(ValidFile, DefaultsFillEverythingButNameAndJoint)
{
    const kh::Robot r = kh::load_robot_file(kDir + "/valid/defaults.yaml");
    EXPECT_EQ(r.name, "one_joint");
    EXPECT_FALSE(r.modified);
    EXPECT_EQ(r.length_unit, "m");
    ASSERT_EQ(r.links.size(), 1u);
    const kh::RobotLink &l = r.links[0];
    EXPECT_FALSE(l.prismatic);
    EXPECT_EQ(l.a, 0);
    EXPECT_EQ(l.alpha, 0);
    EXPECT_EQ(l.d, 0);
    EXPECT_EQ(l.theta, 0);
    EXPECT_EQ(l.offset, 0);
    EXPECT_EQ(l.lo, -kPi);
    EXPECT_EQ(l.hi, kPi);
    expect_identity(r.base);
    expect_identity(r.tool);
    EXPECT_EQ(r.reach(), 0);
}

// EXPECT_DOUBLE_EQ (4 ulp): a degree value times pi/180 is within an ulp or two of the exact
// radian value, which the expectations below are written as.
TEST(ValidFile, DegreesConvertAnglesOnlyAndYaml12NumbersRead)
{
    const kh::Robot r = kh::load_robot_file(kDir + "/valid/deg_units.yaml");
    EXPECT_EQ(r.name, "deg-units_2");
    EXPECT_EQ(r.length_unit, "mm");
    ASSERT_EQ(r.links.size(), 3u);
    const kh::RobotLink &r0 = r.links[0], &p1 = r.links[1], &r2 = r.links[2];
    EXPECT_FALSE(r0.prismatic);
    EXPECT_DOUBLE_EQ(r0.a, 0.001);
    EXPECT_DOUBLE_EQ(r0.alpha, kPi / 2);
    EXPECT_DOUBLE_EQ(r0.d, -0.5);
    EXPECT_DOUBLE_EQ(r0.offset, kPi / 6);
    EXPECT_DOUBLE_EQ(r0.lo, -kPi / 2);
    EXPECT_DOUBLE_EQ(r0.hi, kPi / 4);
    EXPECT_TRUE(p1.prismatic);
    EXPECT_DOUBLE_EQ(p1.a, 0.5);
    EXPECT_DOUBLE_EQ(p1.alpha, -kPi / 4);
    EXPECT_DOUBLE_EQ(p1.theta, kPi);
    EXPECT_EQ(p1.d, 0);
    EXPECT_EQ(p1.offset, 3);  // a length: not converted
    EXPECT_EQ(p1.lo, 2);
    EXPECT_EQ(p1.hi, 10);
    EXPECT_DOUBLE_EQ(r2.alpha, kPi / 12);
    EXPECT_EQ(r2.lo, -kPi);  // the default [-180, 180] deg
    EXPECT_EQ(r2.hi, kPi);
    // (0.001 + 0.5) + (0.5 + max(|2 + 3|, |10 + 3|)) + 0
    EXPECT_DOUBLE_EQ(r.reach(), 14.001);
}

TEST(ValidFile, JsonSyntaxLoadsAsYaml)
{
    const kh::Robot r = kh::load_robot_file(kDir + "/valid/json_syntax.yaml");
    EXPECT_EQ(r.name, "json_robot");
    EXPECT_TRUE(r.modified);
    ASSERT_EQ(r.links.size(), 2u);
    EXPECT_EQ(r.links[0].a, 0.25);
    EXPECT_EQ(r.links[0].alpha, -1.5);
    EXPECT_EQ(r.links[0].d, 0.125);
    EXPECT_EQ(r.links[0].offset, 0.5);
    EXPECT_EQ(r.links[0].lo, -1);
    EXPECT_EQ(r.links[0].hi, 2);
    EXPECT_TRUE(r.links[1].prismatic);
    EXPECT_EQ(r.links[1].theta, 0.75);
    EXPECT_EQ(r.links[1].offset, -0.25);
    EXPECT_EQ(r.tool(2, 3), 0.1);
    expect_identity(r.base);
    // (0.25 + 0.125) + (0 + max(|0 - 0.25|, |0.5 - 0.25|))
    EXPECT_DOUBLE_EQ(r.reach(), 0.625);
}

TEST(ValidFile, BaseAndToolAreReadRowMajorWithinTheirTolerances)
{
    const kh::Robot r = kh::load_robot_file(kDir + "/valid/base_tool.yaml");
    Eigen::Matrix4d base, tool;
    base << 0, -1, 0, 1, 1, 0, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1;
    tool << 1, 0, 0, 0, 0, 0.7071068, -0.7071068, 0, 0, 0.7071068, 0.7071068, 0.05, 1e-10, 0, 0, 1;
    EXPECT_EQ(r.base, base);
    EXPECT_EQ(r.tool, tool);
    EXPECT_DOUBLE_EQ(r.reach(), 0.3);
}

TEST(ValidFile, PrismaticReachTakesTheLargestDOverTheOffsetRange)
{
    const kh::Robot r = kh::load_robot_file(kDir + "/valid/gantry_modified.yaml");
    EXPECT_TRUE(r.modified);
    ASSERT_EQ(r.links.size(), 3u);
    for (const kh::RobotLink &l : r.links) EXPECT_TRUE(l.prismatic);
    EXPECT_EQ(r.links[1].theta, 1.5707963267948966);
    EXPECT_EQ(r.links[2].offset, -1);
    EXPECT_EQ(r.links[2].lo, 0.25);
    // 2 + 1.5 + (0.25 + max(|0.25 - 1|, |1.5 - 1|))
    EXPECT_DOUBLE_EQ(r.reach(), 4.5);
}

TEST(ValidFile, EightLinksIsTheLongestChainAccepted)
{
    const kh::Robot r = kh::load_robot_file(kDir + "/valid/eight_links.yaml");
    EXPECT_EQ(r.links.size(), 8u);
    EXPECT_DOUBLE_EQ(r.reach(), 0.9);  // 7 * 0.1 + max(|-0.2|, |0.1|)
}

TEST(BuiltinRobots, AreTheFourOfSpec5)
{
    EXPECT_EQ(kh::builtin_robots(), (std::vector<std::string>{"panda", "puma560", "sanchez5", "ur5"}));
}

TEST(BuiltinRobots, LoadByNameWithTheirUnitsConverted)
{
    const kh::Robot puma = kh::load_robot("puma560");
    ASSERT_EQ(puma.links.size(), 6u);
    EXPECT_DOUBLE_EQ(puma.links[0].alpha, kPi / 2);
    EXPECT_DOUBLE_EQ(puma.links[2].lo, -225 * kPi / 180);
    const kh::Robot s5 = kh::load_robot("sanchez5");
    EXPECT_EQ(s5.length_unit, "mm");
    ASSERT_EQ(s5.links.size(), 5u);
    EXPECT_TRUE(s5.links[2].prismatic);
    EXPECT_DOUBLE_EQ(s5.links[1].offset, kPi / 2);
    EXPECT_EQ(s5.links[2].hi, 760);
    EXPECT_DOUBLE_EQ(s5.reach(), 106 + 130 + 760);
    const kh::Robot panda = kh::load_robot("panda");
    EXPECT_TRUE(panda.modified);
    EXPECT_EQ(panda.links.size(), 7u);
    EXPECT_EQ(panda.tool(2, 3), 0.103);
    EXPECT_EQ(kh::load_robot("ur5").links.size(), 6u);
}

TEST(BuiltinRobots, AnUnknownNameListsTheBuiltins)
{
    try {
        kh::load_robot("puma650");
        FAIL() << "accepted";
    } catch (const kh::RobotError &e) {
        EXPECT_STREQ(e.what(), "unknown robot 'puma650' (built-in: panda, puma560, sanchez5, ur5)");
    }
}

TEST(LoadRobot, APathIsLoadedAsAFile)
{
    EXPECT_EQ(kh::load_robot(kDir + "/valid/defaults.yaml").name, "one_joint");
}

TEST(LoadRobot, AnUnreadableFileIsRejectedWithItsPath)
{
    EXPECT_EQ(rejection_of("/nonexistent/r.yaml"),
              "/nonexistent/r.yaml: (top): cannot read the file (No such file or directory)");
    EXPECT_EQ(rejection_of(kDir + "/valid"), kDir + "/valid: (top): cannot read the file (Is a directory)");
}

}  // namespace
