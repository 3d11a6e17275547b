// Exceptions a plugin may throw; the SDK turns them into tx_status + text at
// the ABI boundary (see export.hpp), and turns failed calls on other plugins'
// objects back into exceptions (see handles.hpp).
#pragma once

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "texplore/abi.h"

namespace tx {

// Base of every SDK exception; carries the status it maps to.
class Error : public std::runtime_error {
 public:
  Error(tx_status status, const std::string& message)
      : std::runtime_error(message), status_(status) {}
  tx_status status() const noexcept { return status_; }

 private:
  tx_status status_;
};

// A parameter was refused. The message should already name the key and,
// when known, its YAML location (Params does this for you).
class ParameterError : public Error {
 public:
  explicit ParameterError(const std::string& message)
      : Error(TX_ERR_PARAMETER, message) {}
};

// A call received an argument outside its domain (e.g. an action index).
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& message)
      : Error(TX_ERR_INVALID_ARGUMENT, message) {}
};

// The call is not valid in the object's current state.
class StateError : public Error {
 public:
  explicit StateError(const std::string& message)
      : Error(TX_ERR_STATE, message) {}
};

class Unsupported : public Error {
 public:
  explicit Unsupported(const std::string& message)
      : Error(TX_ERR_UNSUPPORTED, message) {}
};

namespace detail {

inline void write_error(tx_error* err, const char* text) noexcept {
  if (err == nullptr) return;
  std::snprintf(err->text, sizeof(err->text), "%s", text ? text : "");
}

// Runs `body` and converts any exception into a status + message.
template <class Body>
tx_status guarded(tx_error* err, Body&& body) noexcept {
  try {
    body();
    if (err) err->text[0] = '\0';
    return TX_OK;
  } catch (const Error& e) {
    write_error(err, e.what());
    return e.status();
  } catch (const std::bad_alloc&) {
    write_error(err, "out of memory");
    return TX_ERR_INTERNAL;
  } catch (const std::exception& e) {
    write_error(err, e.what());
    return TX_ERR_INTERNAL;
  } catch (...) {
    write_error(err, "unknown exception");
    return TX_ERR_INTERNAL;
  }
}

// True when a caller-sized struct has room for `field`.
#define TX_HAS_FIELD(ptr, type, field) \
  ((ptr)->struct_size >= offsetof(type, field) + sizeof(((type*)0)->field))

}  // namespace detail

// Throws tx::Error when a C call failed.
inline void check(tx_status status, const tx_error& err, const char* what) {
  if (status == TX_OK) return;
  std::string msg = err.text[0] ? std::string(err.text) : std::string("failed");
  if (what && *what) msg = std::string(what) + ": " + msg;
  throw Error(status, msg);
}

}  // namespace tx
