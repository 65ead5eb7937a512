#pragma once
// One checked read of a scene JSON value as T, for every scene reader (scene_params.cpp,
// animation_json.cpp). nlohmann's get<int>() of a number outside int's range is undefined
// behaviour for a float (1e23) and a silent wrap for a big integer (2^40 could become a valid
// vertex id), so whole-number types take integers, or floats with no fraction, within
// range only. `what` names the value in the message ("scene: mesh.faces").
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace bcs {

template <class T>
T json_value(const nlohmann::json& v, const std::string& what) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    using L = std::numeric_limits<T>;
    const auto out_of_range = [&] {
      return Error(what + " must be a whole number from " + std::to_string(L::min()) + " to " + std::to_string(L::max()));
    };
    if (v.is_number_unsigned()) {
      if (v.get<unsigned long long>() > static_cast<unsigned long long>(L::max())) throw out_of_range();
      return static_cast<T>(v.get<unsigned long long>());
    }
    if (v.is_number_integer()) {
      const long long x = v.get<long long>();
      if (x < static_cast<long long>(L::min()) || x > static_cast<long long>(L::max())) throw out_of_range();
      return static_cast<T>(x);
    }
    if (v.is_number_float()) {
      const double x = v.get<double>();
      if (!(std::isfinite(x) && x == std::floor(x) && x >= static_cast<double>(L::min()) && x <= static_cast<double>(L::max())))
        throw out_of_range();
      return static_cast<T>(x);
    }
    throw Error(what + " has the wrong type");
  } else {
    try {
      return v.get<T>();
    } catch (const nlohmann::json::exception&) {
      throw Error(what + " has the wrong type");
    }
  }
}

}  // namespace bcs
