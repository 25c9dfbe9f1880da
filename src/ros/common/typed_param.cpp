#include "wheelchair_nav/ros/common/typed_param.hpp"

#include <sstream>

namespace wheelchair_nav {
namespace typed_param {

std::string describe(const XmlRpc::XmlRpcValue& value) {
  using X = XmlRpc::XmlRpcValue;
  X v = value;  // XmlRpcValue's conversions are not const
  std::ostringstream out;
  switch (v.getType()) {
    case X::TypeBoolean: out << "a bool (" << (static_cast<bool>(v) ? "true" : "false") << ")"; break;
    case X::TypeInt: out << "an int (" << static_cast<int>(v) << ")"; break;
    case X::TypeDouble: out << "a double (" << static_cast<double>(v) << ")"; break;
    case X::TypeString: out << "a string ('" << static_cast<std::string>(v) << "')"; break;
    case X::TypeArray: out << "a list of " << v.size(); break;
    case X::TypeStruct: out << "a map"; break;
    case X::TypeDateTime: out << "a date"; break;
    case X::TypeBase64: out << "binary data"; break;
    default: out << "no value"; break;
  }
  return out.str();
}

}  // namespace typed_param
}  // namespace wheelchair_nav
