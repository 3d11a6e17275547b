// The plugin author's side of the SDK: tx::Info and tx::Context
// (context.hpp), a base class per kind (bases.hpp), the adapters that turn a
// class into the C vtables of abi.h (adapters.hpp) and the export macros
// (library.hpp). A plugin author never writes C.
#pragma once

#include "texplore/sdk/adapters.hpp"
#include "texplore/sdk/bases.hpp"
#include "texplore/sdk/context.hpp"
#include "texplore/sdk/library.hpp"
