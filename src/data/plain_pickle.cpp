#include "data/plain_pickle.h"

#include <caffe2/serialize/inline_container.h>
#include <torch/csrc/jit/serialization/export.h>
#include <torch/csrc/jit/serialization/pickler.h>

namespace game {

// As torch::pickle_save (torch/csrc/jit/serialization/pickle.cpp), with tag_aggregates off.
std::vector<char> plain_pickle_save(const c10::IValue& value) {
  std::vector<char> pickle;
  torch::jit::Pickler pickler([&](const char* bytes, size_t size) { pickle.insert(pickle.end(), bytes, bytes + size); },
                              /*tensor_table=*/nullptr, /*type_renamer=*/nullptr, /*memoized_class_types=*/nullptr, /*get_tensor_id=*/nullptr,
                              /*tag_aggregates=*/false);
  pickler.protocol();
  pickler.pushIValue(value);
  pickler.stop();

  // The archive holds the tensors' bytes and the pickle, each record padded to 64 bytes, plus a
  // few headers: reserved once, as growing a large dataset's archive copies it over and over.
  std::size_t bytes = pickle.size() + (std::size_t{1} << 16);
  for (const at::Tensor& t : pickler.tensorData()) bytes += t.nbytes() + 4096;
  std::vector<char> archive;
  archive.reserve(bytes);
  caffe2::serialize::PyTorchStreamWriter writer([&](const void* data, size_t size) {
    const char* bytes = static_cast<const char*>(data);
    archive.insert(archive.end(), bytes, bytes + size);
    return size;
  });
  torch::jit::writeArchiveAndTensors("data", pickle.data(), pickle.size(), pickler.tensorData(), writer);
  writer.writeEndOfFile();
  return archive;
}

}  // namespace game
