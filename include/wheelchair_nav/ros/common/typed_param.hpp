#pragma once
// A ROS parameter's XmlRpc value as the type a config reader asks for, strictly: an int is a
// double, nothing else converts (NodeHandle::param returns the default for a value of the wrong
// type, or rounds a double into an int, without a word: issue 22, finding 10).
#include <xmlrpcpp/XmlRpcValue.h>

#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace wheelchair_nav {
namespace typed_param {

/// What `v` is, as a user reads it: "a string ('fast')", "an int (3)", "a list of 2", ...
std::string describe(const XmlRpc::XmlRpcValue& v);

template <typename T>
struct IsVector : std::false_type {};
template <typename E>
struct IsVector<std::vector<E>> : std::true_type {};

/// "a double", "an int", "a bool", "a string", "a list of strings", ...
template <typename T>
std::string expected() {
  if constexpr (std::is_same_v<T, bool>) return "a bool";
  else if constexpr (std::is_floating_point_v<T>) return "a double";
  else if constexpr (std::is_integral_v<T>) return std::is_signed_v<T> ? "an int" : "a non-negative int";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else if constexpr (IsVector<T>::value) return "a list of " + expected<typename T::value_type>().substr(2) + "s";
  else return "any value";
}

/// `v` as T, or nothing when its type is not T's. Lists: every entry must be the entry type.
template <typename T>
std::optional<T> as(XmlRpc::XmlRpcValue v) {
  using X = XmlRpc::XmlRpcValue;
  if constexpr (std::is_same_v<T, X>) {
    return v;
  } else if constexpr (std::is_same_v<T, bool>) {
    if (v.getType() == X::TypeBoolean) return static_cast<bool>(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (v.getType() == X::TypeDouble) return static_cast<T>(static_cast<double>(v));
    if (v.getType() == X::TypeInt) return static_cast<T>(static_cast<int>(v));
  } else if constexpr (std::is_integral_v<T>) {
    if (v.getType() == X::TypeInt) {
      const int i = v;
      if (i >= 0 || std::is_signed_v<T>) return static_cast<T>(i);
    }
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (v.getType() == X::TypeString) return static_cast<std::string>(v);
  } else if constexpr (IsVector<T>::value) {
    if (v.getType() != X::TypeArray) return std::nullopt;
    T out;
    for (int i = 0; i < v.size(); ++i) {
      auto entry = as<typename T::value_type>(v[i]);
      if (!entry) return std::nullopt;
      out.push_back(*entry);
    }
    return out;
  } else {
    static_assert(IsVector<T>::value, "typed_param::as: a type ParamReader cannot read");
  }
  return std::nullopt;
}

/// Why `v` is not a T ("is a string ('fast') where a double is expected"), naming the first
/// wrong entry of a list; "" when it is one.
template <typename T>
std::string mismatch(const XmlRpc::XmlRpcValue& v) {
  if (as<T>(v)) return "";
  if constexpr (IsVector<T>::value) {
    XmlRpc::XmlRpcValue copy = v;
    if (copy.getType() == XmlRpc::XmlRpcValue::TypeArray)
      for (int i = 0; i < copy.size(); ++i)
        if (!as<typename T::value_type>(copy[i]))
          return "has " + describe(copy[i]) + " at [" + std::to_string(i) + "] where " +
                 expected<typename T::value_type>() + " is expected (" + expected<T>() + ")";
  }
  return "is " + describe(v) + " where " + expected<T>() + " is expected";
}

}  // namespace typed_param
}  // namespace wheelchair_nav
