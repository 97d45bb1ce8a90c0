#include "value_faults.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "agarre/types/basic.hpp"
#include "agarre/types/image.hpp"

namespace agarre::test {
namespace {

double bad_number(Corruption kind, double absurd_value) {
  switch (kind) {
    case Corruption::nan: return std::numeric_limits<double>::quiet_NaN();
    case Corruption::inf: return std::numeric_limits<double>::infinity();
    case Corruption::absurd: return absurd_value;
  }
  return absurd_value;
}

// The slot was made for this type tag (checked when the connection was made): the cast is by tag.
template <class T>
T& value_of(SlotBase& slot) {
  return static_cast<TypedSlot<T>&>(slot).value;
}

}  // namespace

std::optional<std::string> corruption_refusal(const TypeTag& type, Corruption kind) {
  if (type == type_tag<double>() || type == type_tag<std::vector<double>>()) return std::nullopt;
  const bool absurd_only = type == type_tag<std::int64_t>() || type == type_tag<bool>() || type == type_tag<std::string>() ||
                           type == type_tag<Image>();
  if (absurd_only && kind == Corruption::absurd) return std::nullopt;
  if (absurd_only)
    return "values of type " + std::string(type.name) + " cannot hold NaN or infinity: use kind 'absurd' on this connection";
  return "values of type " + std::string(type.name) +
         " cannot be corrupted (numbers are: double, vector<double>; absurd values also int64, bool, string, agarre.Image): use "
         "throw, hang, drop, stale or delay on this connection";
}

void corrupt(SlotBase& slot, Corruption kind, double absurd_value) {
  const TypeTag& t = slot.type();
  const double bad = bad_number(kind, absurd_value);
  if (t == type_tag<double>()) {
    value_of<double>(slot) = bad;
  } else if (t == type_tag<std::vector<double>>()) {
    for (double& x : value_of<std::vector<double>>(slot)) x = bad;
  } else if (t == type_tag<std::int64_t>()) {
    value_of<std::int64_t>(slot) = static_cast<std::int64_t>(absurd_value);
  } else if (t == type_tag<bool>()) {
    value_of<bool>(slot) = !value_of<bool>(slot);
  } else if (t == type_tag<std::string>()) {
    value_of<std::string>(slot) = "\x01injected fault\xff";
  } else if (t == type_tag<Image>()) {
    // A saturated frame: what a camera returns when its exposure runs away.
    Image& image = value_of<Image>(slot);
    image.pixels = cv::Scalar::all(255);  // not setTo(): it allocates a scratch buffer
  }
}

}  // namespace agarre::test
