#pragma once
// Errors thrown by the core. Every message is meant for a person: one line saying what is
// wrong and, where there is one, what to do about it. The web layer and the CLI show
// `what()` as is.
#include <stdexcept>
#include <string>

namespace bcs {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The input file or buffer cannot be read as a mesh (syntax, counts, indices, sizes).
struct ParseError : Error {
  using Error::Error;
};

// The mesh is readable but not what an operation needs (open, non-manifold, non-orientable...).
struct MeshError : Error {
  using Error::Error;
};

// A field request or field file is impossible or malformed (wrong index sum, bad N...).
struct FieldError : Error {
  using Error::Error;
};

// A cover cannot be built or failed one of its checks (the message carries the numbers).
struct CoverError : Error {
  using Error::Error;
};

// An internal invariant failed: this is a bug, never the user's fault.
struct InternalError : Error {
  using Error::Error;
};

}  // namespace bcs
