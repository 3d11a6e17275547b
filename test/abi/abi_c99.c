/* abi.h compiled as strict C99 (-std=c99 -pedantic -Wall -Wextra -Werror):
 * the ABI must be usable from plain C. This file also records the layout the
 * C compiler gives every ABI struct, which test_abi_layout.cpp compares with
 * the C++ compiler's: both sides of the boundary must agree byte for byte. */
#include "texplore/abi.h"

#include "abi_layout.h"

/* Compile-time checks of the frozen layouts and the growth rule. */
typedef char tx_check_rng_frozen[sizeof(tx_rng) == 32 ? 1 : -1];
typedef char tx_check_outcome_frozen[sizeof(tx_outcome) == 2 * sizeof(double) ? 1 : -1];
typedef char tx_check_error_capacity[sizeof(tx_error) == TX_ERROR_CAPACITY ? 1 : -1];

#define TX_LAYOUT_ENTRY(type, field) \
  { #type "." #field, (unsigned long)offsetof(type, field), (unsigned long)sizeof(type) },

static const tx_layout_entry entries[] = {TX_ABI_LAYOUT_FIELDS(TX_LAYOUT_ENTRY)};

size_t tx_abi_c_layout(const tx_layout_entry** out) {
  *out = entries;
  return sizeof(entries) / sizeof(entries[0]);
}

/* A C plugin author's use of the types, so that every declaration is
 * instantiated by the C compiler, not just parsed. */
static tx_status c_step(void* self, uint32_t action, double* obs, tx_step_result* r,
                        tx_error* err) {
  (void)self;
  (void)obs;
  if (action > 1) {
    err->text[0] = 'x';
    err->text[1] = '\0';
    return TX_ERR_INVALID_ARGUMENT;
  }
  r->reward = 0.0;
  r->terminated = 0;
  r->truncated = 0;
  return TX_OK;
}

int tx_abi_c_smoke(void) {
  tx_env_vtable vt = {0};
  tx_step_result r = {0};
  tx_error err;
  double obs[1];
  vt.struct_size = sizeof(vt);
  vt.step = c_step;
  r.struct_size = sizeof(r);
  err.text[0] = '\0';
  return vt.step(NULL, 0, obs, &r, &err) == TX_OK && vt.step(NULL, 2, obs, &r, &err) ==
         TX_ERR_INVALID_ARGUMENT;
}
