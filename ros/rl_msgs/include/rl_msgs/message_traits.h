// What roscpp needs to know of an rl_msgs message besides its fields: its
// type name, the MD5 sum of its definition (publisher and subscriber must
// agree on it to connect), the definition text and its serialized layout.
// The five headers beside this one are written by hand instead of generated
// by catkin's gencpp, so the project builds without a catkin workspace;
// test/ros/test_rl_msgs.cpp checks each MD5 sum against the one ROS's own
// genmsg computes from the .msg files in ../../msg.
#pragma once

#include <ros/message_traits.h>
#include <ros/serialization.h>

#include <boost/shared_ptr.hpp>

// Declares the traits of message `Type` (in namespace rl_msgs). `md5` is the
// 32-digit sum; `high` and `low` are its two halves as 64-bit numbers.
#define RL_MSGS_DECLARE_TRAITS(Type, md5, high, low, definition)                 \
  namespace ros {                                                                \
  namespace message_traits {                                                     \
  template <>                                                                    \
  struct IsMessage<::rl_msgs::Type> : TrueType {};                               \
  template <>                                                                    \
  struct IsMessage<const ::rl_msgs::Type> : TrueType {};                         \
  template <>                                                                    \
  struct HasHeader<::rl_msgs::Type> : FalseType {};                              \
  template <>                                                                    \
  struct MD5Sum<::rl_msgs::Type> {                                               \
    static const char* value() { return md5; }                                   \
    static const char* value(const ::rl_msgs::Type&) { return value(); }         \
    static const uint64_t static_value1 = high;                                  \
    static const uint64_t static_value2 = low;                                   \
  };                                                                             \
  template <>                                                                    \
  struct DataType<::rl_msgs::Type> {                                             \
    static const char* value() { return "rl_msgs/" #Type; }                      \
    static const char* value(const ::rl_msgs::Type&) { return value(); }         \
  };                                                                             \
  template <>                                                                    \
  struct Definition<::rl_msgs::Type> {                                           \
    static const char* value() { return definition; }                            \
    static const char* value(const ::rl_msgs::Type&) { return value(); }         \
  };                                                                             \
  }                                                                              \
  }

// Declares how message `Type` is written and read: the statements given
// visit its fields as `stream.next(m.field);` in the order of its definition,
// each in ROS's wire format (little-endian scalars, bool as one byte, arrays
// and strings prefixed by a uint32 length).
#define RL_MSGS_DECLARE_SERIALIZER(Type, ...)                                    \
  namespace ros {                                                                \
  namespace serialization {                                                      \
  template <>                                                                    \
  struct Serializer<::rl_msgs::Type> {                                           \
    template <typename Stream, typename M>                                       \
    inline static void allInOne(Stream& stream, M m) {                           \
      __VA_ARGS__                                                                \
    }                                                                            \
    ROS_DECLARE_ALLINONE_SERIALIZER                                              \
  };                                                                             \
  }                                                                              \
  }
