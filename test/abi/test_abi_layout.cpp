// abi.h compiled as C++17 (-pedantic -Wall -Wextra -Werror) must give every
// struct the layout the C99 compiler gives it (abi_c99.c), and keep the rules
// abi.h states: growable structs start with struct_size, frozen ones keep
// their size.
#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <string>
#include <type_traits>

#include "abi_layout.h"
#include "texplore/abi.h"

namespace {

struct Entry {
  const char* name;
  unsigned long offset, size;
};

#define TX_LAYOUT_ENTRY(type, field) \
  Entry{#type "." #field, static_cast<unsigned long>(offsetof(type, field)), \
        static_cast<unsigned long>(sizeof(type))},

const Entry kCxx[] = {TX_ABI_LAYOUT_FIELDS(TX_LAYOUT_ENTRY)};

TEST(Abi, CAndCxxAgreeOnEveryLayout) {
  const tx_layout_entry* c = nullptr;
  const size_t n = tx_abi_c_layout(&c);
  ASSERT_EQ(n, sizeof(kCxx) / sizeof(kCxx[0]));
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(std::string(c[i].name), kCxx[i].name);
    EXPECT_EQ(c[i].offset, kCxx[i].offset) << kCxx[i].name << ": offset differs between C and C++";
    EXPECT_EQ(c[i].size, kCxx[i].size) << kCxx[i].name << ": struct size differs between C and C++";
  }
}

TEST(Abi, CCompilerUsesTheTypes) { EXPECT_EQ(tx_abi_c_smoke(), 1); }

// Every field of the released 1.0 header sits at the same offset in the
// current one, and no 1.0 struct shrank: binaries built against 1.0 read and
// write exactly the bytes they always did.
TEST(Abi, EveryAbi10FieldKeepsItsOffset) {
  const tx_layout_entry* old = nullptr;
  const size_t n = tx_abi10_layout(&old);
  ASSERT_GT(n, 100u);
  std::map<std::string, const Entry*> now;
  for (const Entry& e : kCxx) now[e.name] = &e;
  for (size_t i = 0; i < n; ++i) {
    auto it = now.find(old[i].name);
    ASSERT_NE(it, now.end()) << old[i].name << ": a 1.0 field is gone";
    EXPECT_EQ(it->second->offset, old[i].offset) << old[i].name << ": moved since ABI 1.0";
    EXPECT_GE(it->second->size, old[i].size) << old[i].name << ": its struct shrank since ABI 1.0";
  }
}

// 1.1 turned enum-typed struct fields into uint32_t: the same size (and
// alignment) the 1.0 enums had on this platform.
TEST(Abi, EnumFieldsBecameSameSizeIntegers) {
  EXPECT_EQ(tx_abi10_enum_size(), sizeof(uint32_t));
  static_assert(std::is_same_v<decltype(tx_factory::kind), uint32_t>);
  static_assert(std::is_same_v<decltype(tx_object::kind), uint32_t>);
  static_assert(std::is_same_v<decltype(tx_param_spec::type), uint32_t>);
}

// The named header is the prefix every kind's vtable starts with.
template <class Vtable>
constexpr bool starts_with_object_header() {
  return offsetof(Vtable, struct_size) == offsetof(tx_object_header, struct_size) &&
         offsetof(Vtable, destroy) == offsetof(tx_object_header, destroy) &&
         offsetof(Vtable, copy) == offsetof(tx_object_header, copy) &&
         std::is_same_v<decltype(Vtable::destroy), decltype(tx_object_header::destroy)> &&
         std::is_same_v<decltype(Vtable::copy), decltype(tx_object_header::copy)>;
}

TEST(Abi, EveryVtableStartsWithTheObjectHeader) {
  static_assert(starts_with_object_header<tx_env_vtable>());
  static_assert(starts_with_object_header<tx_learner_vtable>());
  static_assert(starts_with_object_header<tx_model_vtable>());
  static_assert(starts_with_object_header<tx_planner_vtable>());
  static_assert(starts_with_object_header<tx_explorer_vtable>());
  SUCCEED();
}

// get_extension was appended: it lies beyond every kind's last 1.0 member.
TEST(Abi, GetExtensionFollowsEveryKindsAbi10Members) {
  EXPECT_GE(offsetof(tx_env_vtable, get_extension), offsetof(tx_env_vtable, realtime_stop) + sizeof(void*));
  EXPECT_GE(offsetof(tx_learner_vtable, get_extension),
            offsetof(tx_learner_vtable, predict_member) + sizeof(void*));
  EXPECT_GE(offsetof(tx_model_vtable, get_extension), offsetof(tx_model_vtable, distribution) + sizeof(void*));
  EXPECT_GE(offsetof(tx_planner_vtable, get_extension),
            offsetof(tx_planner_vtable, model_changed) + sizeof(void*));
  EXPECT_GE(offsetof(tx_explorer_vtable, get_extension),
            offsetof(tx_explorer_vtable, episode_end) + sizeof(void*));
  EXPECT_GE(offsetof(tx_host, get_extension), offsetof(tx_host, destroy_object) + sizeof(void*));
  EXPECT_GE(offsetof(tx_factory, id), offsetof(tx_factory, create) + sizeof(void*));
  EXPECT_GE(offsetof(tx_plan_budget, should_stop), offsetof(tx_plan_budget, deadline_ns) + sizeof(uint64_t));
}

template <class T>
constexpr bool starts_with_struct_size() {
  return offsetof(T, struct_size) == 0 && std::is_same_v<decltype(T::struct_size), uint32_t>;
}

TEST(Abi, GrowableStructsStartWithTheirSize) {
  static_assert(starts_with_struct_size<tx_params_api>());
  static_assert(starts_with_struct_size<tx_param_spec>());
  static_assert(starts_with_struct_size<tx_feature_spec>());
  static_assert(starts_with_struct_size<tx_env_spec>());
  static_assert(starts_with_struct_size<tx_experience>());
  static_assert(starts_with_struct_size<tx_step_result>());
  static_assert(starts_with_struct_size<tx_model_stats>());
  static_assert(starts_with_struct_size<tx_model_sample>());
  static_assert(starts_with_struct_size<tx_object>());
  static_assert(starts_with_struct_size<tx_create_args>());
  static_assert(starts_with_struct_size<tx_host>());
  static_assert(starts_with_struct_size<tx_env_vtable>());
  static_assert(starts_with_struct_size<tx_learner_vtable>());
  static_assert(starts_with_struct_size<tx_model_vtable>());
  static_assert(starts_with_struct_size<tx_plan_budget>());
  static_assert(starts_with_struct_size<tx_planner_vtable>());
  static_assert(starts_with_struct_size<tx_explorer_vtable>());
  static_assert(starts_with_struct_size<tx_factory>());
  static_assert(starts_with_struct_size<tx_library>());
  static_assert(starts_with_struct_size<tx_object_header>());
  static_assert(starts_with_struct_size<tx_host_plugins_ext>());
  static_assert(starts_with_struct_size<tx_host_loader_ext>());
  static_assert(starts_with_struct_size<tx_env_true_model_ext>());
  static_assert(starts_with_struct_size<tx_model_probability_ext>());
  static_assert(starts_with_struct_size<tx_explorer_prediction_error_ext>());
  SUCCEED();
}

TEST(Abi, FrozenLayoutsKeepTheirSize) {
  // Never grow (abi.h): shared random state and the outcome pair.
  static_assert(sizeof(tx_rng) == 32 && std::is_trivially_copyable_v<tx_rng>);
  static_assert(sizeof(tx_outcome) == 16 && offsetof(tx_outcome, probability) == 8);
  static_assert(sizeof(tx_error) == TX_ERROR_CAPACITY);
  // The version fields a host reads before anything else stay where they are.
  static_assert(offsetof(tx_library, abi_major) == 4 && offsetof(tx_library, abi_minor) == 6);
  static_assert(offsetof(tx_host, abi_major) == 4 && offsetof(tx_host, abi_minor) == 6);
  EXPECT_STREQ(TX_ENTRY_SYMBOL, "texplore_plugin_entry");
  EXPECT_EQ(TX_ABI_MAJOR, 1);
  EXPECT_EQ(TX_ABI_MINOR, 5);
}

TEST(Abi, EnumValuesAreStable) {
  // They cross the boundary as integers; renumbering would break old plugins.
  static_assert(TX_OK == 0 && TX_ERR_INVALID_ARGUMENT == 1 && TX_ERR_PARAMETER == 2 &&
                TX_ERR_STATE == 3 && TX_ERR_BUFFER_TOO_SMALL == 4 && TX_ERR_UNSUPPORTED == 5 &&
                TX_ERR_ABI == 6 && TX_ERR_NOT_FOUND == 7 && TX_ERR_INTERNAL == 8);
  static_assert(TX_KIND_ENV == 1 && TX_KIND_LEARNER == 2 && TX_KIND_MODEL == 3 &&
                TX_KIND_PLANNER == 4 && TX_KIND_EXPLORER == 5);
  static_assert(TX_PARAM_INT == 1 && TX_PARAM_NODE == 8);
  static_assert(TX_NODE_NULL == 0 && TX_NODE_MAP == 3);
  SUCCEED();
}

}  // namespace
