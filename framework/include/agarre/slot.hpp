// Storage of one port value: the value, whether it is present this cycle, and its stamp.
// An output owns its slot; connected inputs read it in place (no copy), as in the
// thesis's shared-memory data transmission (§3.1.2).
#pragma once

#include <vector>

#include "agarre/port_type.hpp"
#include "agarre/stamp.hpp"

namespace agarre {

class SlotBase {
 public:
  explicit SlotBase(TypeTag type) : type_(type) {}
  SlotBase(const SlotBase&) = delete;
  SlotBase& operator=(const SlotBase&) = delete;
  virtual ~SlotBase() = default;

  const TypeTag& type() const { return type_; }
  bool present() const { return present_; }
  const Stamp& stamp() const { return stamp_; }
  void clear() { present_ = false; }
  void mark_present(const Stamp& s) {
    present_ = true;
    stamp_ = s;
  }

  // False when the type has no serializer (the recorder then reports the connection).
  virtual bool serializable() const = 0;
  virtual void serialize(ByteWriter& w) const = 0;
  // Throws DecodeError on malformed bytes; the slot is then left absent.
  virtual void deserialize(ByteReader& r) = 0;
  // Deep copy of value, presence and stamp from a slot of the same type tag.
  virtual void copy_from(const SlotBase& other) = 0;

 private:
  TypeTag type_;
  bool present_ = false;
  Stamp stamp_{};
};

template <PortType T>
class TypedSlot final : public SlotBase {
 public:
  TypedSlot() : SlotBase(type_tag<T>()) {}
  T value{};

  bool serializable() const override { return SerializablePortType<T>; }
  void serialize(ByteWriter& w) const override {
    if constexpr (SerializablePortType<T>) PortTraits<T>::serialize(value, w);
  }
  void deserialize(ByteReader& r) override {
    clear();
    if constexpr (SerializablePortType<T>) PortTraits<T>::deserialize(r, value);
  }
  void copy_from(const SlotBase& other) override {
    // Same tag was checked when the connection was made; the cast is by tag, not typeid.
    const auto& o = static_cast<const TypedSlot<T>&>(other);
    if (o.present()) {
      copy_value(o.value, value);
      mark_present(o.stamp());
    } else {
      clear();
    }
  }
};

}  // namespace agarre
