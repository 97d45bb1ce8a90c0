// Port type identity across shared libraries: a registered name plus a layout tag
// (version, size), never typeid, since two libraries may disagree on typeid of one type.
#pragma once

#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>

#include "agarre/serialization.hpp"

namespace agarre {

// Specialize for every type used on a port (or use AGARRE_PORT_TYPE):
//   static constexpr std::string_view name;   e.g. "agarre.Image"
//   static constexpr std::uint32_t version;   bump when the layout or meaning changes
// Optional members:
//   static void serialize(const T&, ByteWriter&);  static void deserialize(ByteReader&, T&);
//   static void copy(const T& from, T& to);        deep copy reusing `to`'s storage (delays)
template <class T>
struct PortTraits;

struct TypeTag {
  std::string_view name;      // registered type name; "*" for ports that accept any type
  std::uint32_t version = 0;  // layout/meaning version of that name
  std::uint32_t size = 0;     // sizeof(T) as compiled, catches silent layout drift

  bool is_any() const { return name == "*"; }
  bool operator==(const TypeTag& o) const {
    return name == o.name && version == o.version && size == o.size;
  }
  std::string str() const {
    return std::string(name) + " v" + std::to_string(version) + " (" + std::to_string(size) + " bytes)";
  }
};

template <class T>
concept PortType = requires {
  { PortTraits<T>::name } -> std::convertible_to<std::string_view>;
  { PortTraits<T>::version } -> std::convertible_to<std::uint32_t>;
};

template <class T>
concept SerializablePortType = PortType<T> && requires(const T& c, T& m, ByteWriter& w, ByteReader& r) {
  PortTraits<T>::serialize(c, w);
  PortTraits<T>::deserialize(r, m);
};

template <PortType T>
constexpr TypeTag type_tag() {
  return TypeTag{PortTraits<T>::name, PortTraits<T>::version, static_cast<std::uint32_t>(sizeof(T))};
}

inline constexpr TypeTag kAnyType{"*", 0, 0};

// Deep copy used for delayed connections (a shallow copy of a cv::Mat would alias the
// producer's buffer, which it overwrites next cycle).
template <PortType T>
void copy_value(const T& from, T& to) {
  if constexpr (requires { PortTraits<T>::copy(from, to); }) {
    PortTraits<T>::copy(from, to);
  } else {
    to = from;
  }
}

}  // namespace agarre

// Declares the identity of a port type, to be used at namespace scope outside any namespace.
#define AGARRE_PORT_TYPE(TYPE, NAME, VERSION)                 \
  template <>                                                 \
  struct agarre::PortTraits<TYPE> {                           \
    static constexpr std::string_view name = NAME;            \
    static constexpr std::uint32_t version = VERSION;         \
  }
