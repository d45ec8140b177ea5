#include "data/dataset_file.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <sstream>
#include <string_view>

#include <caffe2/serialize/inline_container.h>
#include <torch/csrc/jit/serialization/unpickler.h>
#include <torch/serialize.h>
#include <torch/torch.h>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "data/pickle_scan.h"
#include "data/plain_pickle.h"
#include "rl/task_json.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/json_integer.h"
#include "util/json_text.h"
#include "util/zip_structure.h"

namespace game {

namespace {

template <typename T>
torch::Tensor to_tensor(const std::vector<T>& values, std::vector<std::int64_t> shape, torch::Dtype dtype) {
  return torch::from_blob(const_cast<T*>(values.data()), shape, dtype).clone();
}

// The dataset's pickle unpickled as torch::pickle_load does (readArchiveAndTensors in LibTorch's
// import_read.cpp), keeping the size of the record behind each tensor storage: LibTorch makes a
// storage at the size its pickle claims (numel x the storage type's size) over the record's
// bytes, however many those are, so the claim must be checked against them.
struct PickledDict {
  c10::IValue value;
  std::map<const void*, std::size_t> record_bytes;  // storage data -> its record's size
};

PickledDict unpickle(const std::string& bytes, const std::vector<ZipEntry>& entries, const std::string& path) {
  for (const ZipEntry& e : entries)  // LibTorch stores every record: a compressed one would be inflated to any size it declares
    if (e.method != 0 || e.size != e.uncompressed_size) throw IoError(fmt::format("{}: entry '{}' is compressed, which no dataset is", path, e.name));
  PickledDict out;
  try {
    std::istringstream stream(bytes);
    caffe2::serialize::PyTorchStreamReader reader(&stream);
    auto [pickle, pickle_size] = reader.getRecord("data.pkl");
    const std::string_view text(static_cast<const char*>(pickle.get()), pickle_size);
    check_data_pickle(text, path);
    std::size_t read = 0;
    auto read_pickle = [&](char* buffer, std::size_t length) {
      length = std::min(length, text.size() - read);
      std::memcpy(buffer, text.data() + read, length);
      read += length;
      return length;
    };
    auto read_record = [&](const std::string& key) {
      auto [data, size] = reader.getRecord("data/" + key);
      out.record_bytes[data.get()] = size;
      return std::move(data);
    };
    torch::jit::Unpickler unpickler(read_pickle, nullptr, nullptr, read_record, c10::nullopt);
    unpickler.set_version(reader.version());
    out.value = unpickler.parse_ivalue();
  } catch (const IoError&) {
    throw;
  } catch (const std::exception&) {
    throw IoError(fmt::format("{}: not a readable torch pickle file (truncated or not a dataset)", path));
  }
  return out;
}

// A pickled tensor is a view (offset, sizes, strides) into a storage whose bytes the file holds;
// the view is the file's claim, so it must lie inside them before anything reads through it.
void check_within_storage(const torch::Tensor& t, const PickledDict& file, const std::string& path, const char* key) {
  const std::int64_t offset = t.storage_offset();
  if (offset < 0) throw IoError(fmt::format("{}: field '{}' has a negative storage offset ({})", path, key, offset));
  long double last = static_cast<long double>(offset);
  for (std::int64_t d = 0; d < t.dim(); ++d)
    if (t.size(d) < 0) throw IoError(fmt::format("{}: field '{}' has a negative size ({} in dimension {})", path, key, t.size(d), d));
  for (std::int64_t d = 0; d < t.dim(); ++d) {
    if (t.size(d) == 0) return;  // no element is read
    if (t.stride(d) < 0) throw IoError(fmt::format("{}: field '{}' has a negative stride ({} in dimension {})", path, key, t.stride(d), d));
    last += static_cast<long double>(t.size(d) - 1) * static_cast<long double>(t.stride(d));
  }
  const long double needed = (last + 1) * static_cast<long double>(t.element_size());
  const auto record = t.storage() ? file.record_bytes.find(t.storage().data()) : file.record_bytes.end();
  const std::size_t held = record == file.record_bytes.end() ? 0 : std::min(record->second, t.storage().nbytes());
  if (needed > static_cast<long double>(held))
    throw IoError(fmt::format("{}: field '{}' reaches byte {:.0f} of a storage of {} bytes (edited or truncated)", path, key, static_cast<double>(needed), held));
}

torch::Tensor field(const PickledDict& file, const std::string& path, const char* key, torch::Dtype dtype, const std::vector<std::int64_t>& shape) {
  const c10::impl::GenericDict dict = file.value.toGenericDict();
  if (!dict.contains(key)) throw IoError(fmt::format("{}: missing field '{}'", path, key));
  const c10::IValue value = dict.at(key);
  if (!value.isTensor()) throw IoError(fmt::format("{}: field '{}' is not a tensor", path, key));
  torch::Tensor t = value.toTensor();
  if (t.scalar_type() != dtype)
    throw IoError(fmt::format("{}: field '{}' has dtype {}, expected {}", path, key, std::string(c10::toString(t.scalar_type())),
                              std::string(c10::toString(dtype))));
  if (t.sizes().vec() != shape)
    throw IoError(fmt::format("{}: field '{}' has shape [{}], expected [{}]", path, key, fmt::join(t.sizes().vec(), ", "), fmt::join(shape, ", ")));
  check_within_storage(t, file, path, key);
  return t.contiguous();
}

// The number of tuples: the first dimension of every per-tuple field present, which must agree;
// when they do not, all are named, so a short field is not blamed on the next one checked.
std::int64_t tuple_count(const c10::impl::GenericDict& dict, const std::string& path) {
  std::vector<std::string> sizes;
  std::int64_t n = -1;
  bool agree = true;
  for (const char* key : {"states", "actions", "rewards", "next_states", "terminated", "durations"}) {
    if (!dict.contains(key) || !dict.at(key).isTensor() || dict.at(key).toTensor().dim() == 0) continue;
    const std::int64_t rows = dict.at(key).toTensor().size(0);
    agree = agree && (n < 0 || rows == n);
    if (n < 0) n = rows;
    sizes.push_back(fmt::format("{} {}", key, rows));
  }
  if (!agree) throw IoError(fmt::format("{}: the fields disagree on the number of tuples ({}): truncated or edited", path, fmt::join(sizes, ", ")));
  return n;
}

template <typename T>
std::vector<T> to_vector(const torch::Tensor& t) {
  const T* data = t.data_ptr<T>();
  return std::vector<T>(data, data + t.numel());
}

}  // namespace

void save_dataset(const std::string& path, const TransitionDataset& data) {
  data.validate(path);
  const auto n = static_cast<std::int64_t>(data.size());
  const std::int64_t m = data.num_state_variables();
  nlohmann::json meta = file_meta(data.task, "game.transitions", kDatasetFormatVersion);
  meta["seed"] = data.seed;
  meta["collection"] = data.collection;
  meta["episodes"] = data.episodes;
  meta["transition"] = data.transition;

  c10::impl::GenericDict dict(c10::StringType::get(), c10::AnyType::get());
  dict.insert("states", to_tensor(data.states, {n, m}, torch::kFloat32));
  dict.insert("actions", to_tensor(data.actions, {n}, torch::kInt64));
  dict.insert("rewards", to_tensor(data.rewards, {n}, torch::kFloat32));
  dict.insert("next_states", to_tensor(data.next_states, {n, m}, torch::kFloat32));
  dict.insert("terminated", to_tensor(data.terminated, {n}, torch::kUInt8).to(torch::kBool));
  dict.insert("durations", to_tensor(data.durations, {n}, torch::kInt64));
  dict.insert("meta", meta.dump());
  const std::vector<char> bytes = plain_pickle_save(c10::IValue(dict));  // Python's torch.load(weights_only=True) reads it
  write_file_atomically(path, [&](std::ostream& file) { file.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); }, /*binary=*/true);
}

TransitionDataset load_dataset(const std::string& path) {
  const std::string bytes = read_file(path);
  // Our zip reader first: LibTorch's overruns on some malformed archives.
  const PickledDict file = unpickle(bytes, check_zip_structure(bytes, path), path);
  const c10::IValue& value = file.value;
  if (!value.isGenericDict()) throw IoError(fmt::format("{}: expected a dict of tensors and a meta string", path));
  const auto dict = value.toGenericDict();
  if (!dict.contains("meta") || !dict.at("meta").isString()) throw IoError(fmt::format("{}: missing field 'meta' (a JSON string)", path));

  TransitionDataset data;
  int version = kDatasetFormatVersion;
  try {
    const auto meta = parse_json(dict.at("meta").toStringRef(), path + ": meta");
    data.task = task_from_file_meta(meta, "game.transitions", kDatasetFormatVersion, path, kOldestDatasetFormatVersion);
    version = json_integer<int>(meta.at("version"), "meta.version");
    data.transition = meta.value("transition", std::string("decision"));
    if (data.transition != "decision" && data.transition != "cycle")
      throw InputError(fmt::format("meta.transition must be \"decision\" or \"cycle\", got '{}'", data.transition));
    data.seed = json_integer<std::uint64_t>(meta.at("seed"), "meta.seed");
    data.collection = meta.at("collection").get<std::string>();
    data.episodes = json_integer<long>(meta.at("episodes"), "meta.episodes", 0);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: bad meta: {}", path, e.what()));
  } catch (const InputError& e) {  // a task no learner can use, or JSON refused
    const std::string what = e.what();
    throw IoError(what.rfind(path, 0) == 0 ? what : fmt::format("{}: bad meta: {}", path, what));
  }
  if (!dict.contains("actions")) throw IoError(fmt::format("{}: missing field 'actions'", path));
  const torch::Tensor actions = dict.at("actions").isTensor() ? dict.at("actions").toTensor() : torch::Tensor();
  if (!actions.defined() || actions.dim() != 1) throw IoError(fmt::format("{}: field 'actions' must be a 1-D int64 tensor", path));
  const std::int64_t n = tuple_count(dict, path);
  const std::int64_t m = data.task.num_state_variables();
  data.states = to_vector<float>(field(file, path, "states", torch::kFloat32, {n, m}));
  data.actions = to_vector<std::int64_t>(field(file, path, "actions", torch::kInt64, {n}));
  data.rewards = to_vector<float>(field(file, path, "rewards", torch::kFloat32, {n}));
  data.next_states = to_vector<float>(field(file, path, "next_states", torch::kFloat32, {n, m}));
  data.terminated = to_vector<std::uint8_t>(field(file, path, "terminated", torch::kBool, {n}).to(torch::kUInt8));
  data.durations = version >= 2 ? to_vector<std::int64_t>(field(file, path, "durations", torch::kInt64, {n}))
                                : std::vector<std::int64_t>(static_cast<std::size_t>(n), 1);
  data.validate(path);
  return data;
}

}  // namespace game
