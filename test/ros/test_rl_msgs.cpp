// The rl_msgs messages are the book's interface exactly: their definitions
// are byte for byte the fields the interface lists, the .msg files shipped in
// ros/rl_msgs/msg hold the same text, and the MD5 sums and wire bytes of the
// hand-written C++ headers equal what ROS's own genmsg and genpy make of the
// .msg files (test/ros/msg_reference.py), so a node built from either
// connects to the other.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>

#include "rl_msgs/RLAction.h"
#include "rl_msgs/RLEnvDescription.h"
#include "rl_msgs/RLEnvSeedExperience.h"
#include "rl_msgs/RLExperimentInfo.h"
#include "rl_msgs/RLStateReward.h"

namespace {

namespace mt = ros::message_traits;

// The interface as the book's ROS package defines it (the list).
const std::map<std::string, std::string> kInterface = {
    {"rl_msgs/RLStateReward", "float32[] state\nfloat32 reward\nbool terminal\n"},
    {"rl_msgs/RLAction", "int32 action\n"},
    {"rl_msgs/RLEnvDescription",
     "float32 num_actions\nfloat32 num_states\nfloat32[] min_state_range\nfloat32[] max_state_range\n"
     "float32 max_reward\nfloat32 reward_range\nbool stochastic\nbool episodic\nstring title\n"},
    {"rl_msgs/RLEnvSeedExperience",
     "float32[] from_state\nint32 action\nfloat32[] to_state\nfloat32 reward\nbool terminal\n"},
    {"rl_msgs/RLExperimentInfo", "int32 episode_number\nfloat32 episode_reward\nint32 number_actions\n"},
};

struct Reference {
  std::map<std::string, std::string> md5, bytes;
};

// Runs msg_reference.py with the system Python that has ROS's genmsg.
const Reference& reference() {
  static const Reference ref = [] {
    Reference r;
    const std::string cmd = std::string(TEXPLORE_ROS_PYTHON) + " " + TEXPLORE_SOURCE_DIR +
                            "/test/ros/msg_reference.py " + TEXPLORE_SOURCE_DIR + "/ros/rl_msgs/msg 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return r;
    std::string out;
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof(buf), p)) out.append(buf, n);
    const int status = pclose(p);
    EXPECT_EQ(status, 0) << cmd << "\n" << out;
    std::istringstream lines(out);
    std::string kind, type, value;
    while (lines >> kind >> type >> value) (kind == "md5" ? r.md5 : r.bytes)[type] = value;
    return r;
  }();
  return ref;
}

template <class M>
std::string wire_hex(const M& m) {
  const uint32_t n = ros::serialization::serializationLength(m);
  std::vector<uint8_t> buf(n);
  ros::serialization::OStream out(buf.data(), n);
  ros::serialization::serialize(out, m);
  std::ostringstream hex;
  for (uint8_t b : buf) hex << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(b);
  return hex.str();
}

template <class M>
M read_back(const M& m) {
  const uint32_t n = ros::serialization::serializationLength(m);
  std::vector<uint8_t> buf(n);
  ros::serialization::OStream out(buf.data(), n);
  ros::serialization::serialize(out, m);
  M back;
  ros::serialization::IStream in(buf.data(), n);
  ros::serialization::deserialize(in, back);
  return back;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The traits of M agree with the interface, the shipped file and ROS.
template <class M>
void expect_matches_ros(const M& sample) {
  const std::string type = mt::DataType<M>::value();
  SCOPED_TRACE(type);
  ASSERT_EQ(kInterface.count(type), 1u) << "not a message of the interface";
  EXPECT_EQ(mt::Definition<M>::value(), kInterface.at(type));
  const std::string file = std::string(TEXPLORE_SOURCE_DIR) + "/ros/rl_msgs/msg/" + type.substr(8) + ".msg";
  EXPECT_EQ(file_text(file), kInterface.at(type)) << file;
  ASSERT_EQ(reference().md5.count(type), 1u) << "genmsg gave no MD5 sum";
  const std::string md5 = mt::MD5Sum<M>::value();
  EXPECT_EQ(md5, reference().md5.at(type));
  std::ostringstream halves;
  halves << std::hex << std::setw(16) << std::setfill('0') << mt::MD5Sum<M>::static_value1 << std::setw(16)
         << mt::MD5Sum<M>::static_value2;
  EXPECT_EQ(halves.str(), md5) << "static_value1/2 are not the two halves of the sum";
  EXPECT_EQ(wire_hex(sample), reference().bytes.at(type)) << "the wire bytes differ from genpy's";
  EXPECT_EQ(wire_hex(read_back(sample)), wire_hex(sample)) << "reading the bytes back changes the message";
}

TEST(RlMsgs, StateRewardIsTheBooksMessage) {
  rl_msgs::RLStateReward m;
  m.state = {1.5f, -2.0f};
  m.reward = -1;
  m.terminal = true;
  expect_matches_ros(m);
}

TEST(RlMsgs, ActionIsTheBooksMessage) {
  rl_msgs::RLAction m;
  m.action = 3;
  expect_matches_ros(m);
}

TEST(RlMsgs, EnvDescriptionIsTheBooksMessage) {
  rl_msgs::RLEnvDescription m;
  m.num_actions = 4;
  m.num_states = 2;
  m.min_state_range = {0, 0};
  m.max_state_range = {10, 5};
  m.max_reward = 0;
  m.reward_range = 1;
  m.stochastic = true;
  m.episodic = true;
  m.title = "two rooms";
  expect_matches_ros(m);
}

TEST(RlMsgs, SeedExperienceIsTheBooksMessage) {
  rl_msgs::RLEnvSeedExperience m;
  m.from_state = {1, 2};
  m.action = 1;
  m.to_state = {1, 3};
  m.reward = -1;
  m.terminal = false;
  expect_matches_ros(m);
}

TEST(RlMsgs, ExperimentInfoIsTheBooksMessage) {
  rl_msgs::RLExperimentInfo m;
  m.episode_number = 7;
  m.episode_reward = -42.5f;
  m.number_actions = 43;
  expect_matches_ros(m);
}

// Every .msg file shipped is one of the interface's: none extra, none missing.
TEST(RlMsgs, ShipsExactlyTheInterfacesFiles) {
  EXPECT_EQ(reference().md5.size(), kInterface.size());
  for (const auto& kv : kInterface) EXPECT_EQ(reference().md5.count(kv.first), 1u) << kv.first;
}

}  // namespace
