#include "recordings.hpp"

#include "agarre/host/recording.hpp"
#include "agarre/slot.hpp"
#include "agarre/types/basic.hpp"

namespace agarre::sim::test {
namespace {

template <PortType T>
void write_recording(const std::string& path, const std::vector<T>& values) {
  const TypeTag tag = type_tag<T>();
  RecordingWriter writer(path, RecordingHeader{std::string(tag.name), tag.version, tag.size, "sim component test"});
  TypedSlot<T> slot;
  for (std::size_t k = 0; k < values.size(); ++k) {
    slot.value = values[k];
    const Stamp stamp{k, 0.04 * static_cast<double>(k)};
    slot.mark_present(stamp);
    writer.write(slot, stamp.cycle, stamp.time_s);
  }
}

}  // namespace

void write_vector_recording(const std::string& path, const std::vector<std::vector<double>>& values) {
  write_recording(path, values);
}
void write_string_recording(const std::string& path, const std::vector<std::string>& values) {
  write_recording(path, values);
}

}  // namespace agarre::sim::test
