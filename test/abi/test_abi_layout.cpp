// abi.h compiled as C++17 (-pedantic -Wall -Wextra -Werror) must give every
// struct the layout the C99 compiler gives it (abi_c99.c), and keep the rules
// abi.h states: growable structs start with struct_size, frozen ones keep
// their size.
#include <gtest/gtest.h>

#include <cstddef>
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
