/* The ABI 1.0 layout, as the frozen 1.0 header (abi10/texplore/abi.h, found
 * first on this file's include path) gives it to a C99 compiler: what
 * binaries built against the released ABI rely on. test_abi_layout.cpp
 * checks that the current header keeps every 1.0 field where it was. */
#include "texplore/abi.h"

#include "abi_layout.h"

#if TX_ABI_MAJOR != 1 || TX_ABI_MINOR != 0
#error "abi10_layout.c must be compiled against the frozen ABI 1.0 header"
#endif

#define TX_LAYOUT_ENTRY(type, field) \
  { #type "." #field, (unsigned long)offsetof(type, field), (unsigned long)sizeof(type) },

static const tx_layout_entry entries[] = {TX_ABI10_LAYOUT_FIELDS(TX_LAYOUT_ENTRY)};

size_t tx_abi10_layout(const tx_layout_entry** out) {
  *out = entries;
  return sizeof(entries) / sizeof(entries[0]);
}

size_t tx_abi10_enum_size(void) { return sizeof(tx_kind); }
