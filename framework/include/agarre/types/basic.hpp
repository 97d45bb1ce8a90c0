// Built-in port types: scalars, text and numeric vectors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agarre/port_type.hpp"

namespace agarre::detail {
template <class T>
struct ArithmeticTraits {
  static void serialize(const T& v, ByteWriter& w) { w.put<T>(v); }
  static void deserialize(ByteReader& r, T& v) { v = r.get<T>(); }
};
}  // namespace agarre::detail

template <>
struct agarre::PortTraits<double> : agarre::detail::ArithmeticTraits<double> {
  static constexpr std::string_view name = "double";
  static constexpr std::uint32_t version = 1;
};
template <>
struct agarre::PortTraits<std::int64_t> : agarre::detail::ArithmeticTraits<std::int64_t> {
  static constexpr std::string_view name = "int64";
  static constexpr std::uint32_t version = 1;
};
template <>
struct agarre::PortTraits<bool> {
  static constexpr std::string_view name = "bool";
  static constexpr std::uint32_t version = 1;
  static void serialize(const bool& v, ByteWriter& w) { w.put<std::uint8_t>(v ? 1 : 0); }
  static void deserialize(ByteReader& r, bool& v) { v = r.get<std::uint8_t>() != 0; }
};
template <>
struct agarre::PortTraits<std::string> {
  static constexpr std::string_view name = "string";
  static constexpr std::uint32_t version = 1;
  static void serialize(const std::string& v, ByteWriter& w) { w.put_string(v); }
  static void deserialize(ByteReader& r, std::string& v) { v = r.get_string(); }
};
template <>
struct agarre::PortTraits<std::vector<double>> {
  static constexpr std::string_view name = "vector<double>";
  static constexpr std::uint32_t version = 1;
  static void serialize(const std::vector<double>& v, ByteWriter& w) {
    w.put<std::uint32_t>(static_cast<std::uint32_t>(v.size()));
    w.put_bytes(v.data(), v.size() * sizeof(double));
  }
  static void deserialize(ByteReader& r, std::vector<double>& v) {
    const auto n = r.get<std::uint32_t>();
    const auto* p = r.take(std::size_t{n} * sizeof(double));
    v.resize(n);
    std::memcpy(v.data(), p, std::size_t{n} * sizeof(double));
  }
};
