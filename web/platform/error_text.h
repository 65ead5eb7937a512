#pragma once
// The one line the page shows for any exception the app catches: a core Error's own message,
// and for std::bad_alloc (malloc found no memory: in the browser a failed memory.grow, the
// device's limit, which can come before the memory budget's estimate says the edit is too
// big) what happened and what to do, since "std::bad_alloc" says neither. Every caller keeps
// the scene shown when an edit throws (SceneJobs, the bridge), so the line says so.
#include <exception>
#include <string>

namespace bcs::web {

inline constexpr const char* kOutOfMemoryText =
    "out of memory: this device gave the app no more memory, so the scene shown is kept; try a "
    "smaller N or a coarser surface, or close other tabs";

std::string error_text(const std::exception& e);

}  // namespace bcs::web
