// Corrupting a value in place, whatever port type carries it, for the types that hold
// numbers: double, vector<double>, int64, bool, string and images.
#pragma once

#include <optional>
#include <string>

#include "agarre/slot.hpp"

namespace agarre::test {

enum class Corruption { nan, inf, absurd };

// Why `type` cannot carry `kind`, or nothing when it can.
std::optional<std::string> corruption_refusal(const TypeTag& type, Corruption kind);
// Corrupts the slot's value (present or not); the slot's type passed corruption_refusal.
void corrupt(SlotBase& slot, Corruption kind, double absurd_value);

}  // namespace agarre::test
