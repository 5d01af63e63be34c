// SPDX-License-Identifier: MIT
#include "infer/onnx_graph.h"

#include <algorithm>
#include <set>
#include <unordered_map>

#include <fmt/format.h>
#include <onnx/onnx_pb.h>

#include "core/files.h"

namespace graspkit::infer {
namespace {

std::vector<int64_t> ShapeOf(const onnx::ValueInfoProto& value) {
  std::vector<int64_t> shape;
  if (!value.type().has_tensor_type() || !value.type().tensor_type().has_shape()) return shape;
  for (const auto& dim : value.type().tensor_type().shape().dim()) {
    shape.push_back(dim.has_dim_value() ? dim.dim_value() : -1);
  }
  return shape;
}

int64_t IntAttribute(const onnx::NodeProto& node, const std::string& name, int64_t fallback) {
  for (const auto& a : node.attribute()) {
    if (a.name() == name) return a.i();
  }
  return fallback;
}

// Producer node of each tensor and the initializers by name.
struct GraphIndex {
  std::unordered_map<std::string, int> producer;
  std::unordered_map<std::string, const onnx::TensorProto*> initializers;

  explicit GraphIndex(const onnx::GraphProto& g) {
    for (int i = 0; i < g.node_size(); ++i) {
      for (const auto& out : g.node(i).output()) producer[out] = i;
    }
    for (const auto& t : g.initializer()) initializers[t.name()] = &t;
  }
  const onnx::NodeProto* Producer(const onnx::GraphProto& g, const std::string& tensor) const {
    auto it = producer.find(tensor);
    return it == producer.end() ? nullptr : &g.node(it->second);
  }
  // Output channels of a Conv node (its weight's first dimension), 0 when not a Conv.
  int ConvChannels(const onnx::NodeProto* node) const {
    if (!node || node->op_type() != "Conv" || node->input_size() < 2) return 0;
    auto it = initializers.find(node->input(1));
    if (it == initializers.end() || it->second->dims_size() < 1) return 0;
    return static_cast<int>(it->second->dims(0));
  }
};

// The Conv outputs that a level-joining Concat (axis 2 of [1, C, H*W] views) gathers: each
// input must be Reshape(X) with X the output of `accept`; returns the X tensors.
template <typename Accept>
std::vector<std::string> JoinedLevels(const onnx::GraphProto& g, const GraphIndex& index, const onnx::NodeProto& join,
                                      Accept accept) {
  std::vector<std::string> levels;
  if (join.op_type() != "Concat" || IntAttribute(join, "axis", 0) != 2 || join.input_size() < 2) return {};
  for (const auto& in : join.input()) {
    const onnx::NodeProto* reshape = index.Producer(g, in);
    if (!reshape || reshape->op_type() != "Reshape" || reshape->input_size() < 1) return {};
    if (!accept(index.Producer(g, reshape->input(0)))) return {};
    levels.push_back(reshape->input(0));
  }
  return levels;
}

}  // namespace

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::string text = "[";
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i) text += ", ";
    text += shape[i] < 0 ? "?" : std::to_string(shape[i]);
  }
  return text + "]";
}

OnnxGraph::OnnxGraph(std::unique_ptr<onnx::ModelProto> model) : model_(std::move(model)) {}
OnnxGraph::OnnxGraph(OnnxGraph&&) noexcept = default;
OnnxGraph& OnnxGraph::operator=(OnnxGraph&&) noexcept = default;
OnnxGraph::~OnnxGraph() = default;

Result<OnnxGraph> OnnxGraph::Load(const std::filesystem::path& path) {
  auto bytes = ReadFile(path);
  if (!bytes) return Fail(bytes.error());
  return Parse(*bytes, path.string());
}

Result<OnnxGraph> OnnxGraph::Parse(const std::string& bytes, const std::string& path) {
  if (bytes.empty()) return Fail("empty file, not an ONNX model", path);
  auto model = std::make_unique<onnx::ModelProto>();
  if (!model->ParseFromString(bytes)) {
    return Fail("not an ONNX model (the protobuf does not parse: truncated or another kind of file)", path);
  }
  if (!model->has_graph() || model->graph().node_size() == 0) {
    return Fail("an ONNX file without a graph (no nodes)", path);
  }
  if (model->graph().output_size() == 0) return Fail("the ONNX graph has no outputs", path);
  return OnnxGraph(std::move(model));
}

std::vector<TensorInfo> OnnxGraph::Inputs() const {
  std::set<std::string> initializers;
  for (const auto& t : model_->graph().initializer()) initializers.insert(t.name());
  std::vector<TensorInfo> inputs;
  for (const auto& in : model_->graph().input()) {
    if (!initializers.count(in.name())) inputs.push_back({in.name(), ShapeOf(in)});
  }
  return inputs;
}

Status OnnxGraph::SetBatch(int64_t batch) {
  if (batch < 1) return Fail("SetBatch: the batch must be at least 1");
  std::set<std::string> initializers;
  for (const auto& t : model_->graph().initializer()) initializers.insert(t.name());
  for (auto& in : *model_->mutable_graph()->mutable_input()) {
    if (initializers.count(in.name())) continue;
    auto* shape = in.mutable_type()->mutable_tensor_type()->mutable_shape();
    if (shape->dim_size() == 0) return Fail("input '" + in.name() + "' has no shape to set a batch in");
    shape->mutable_dim(0)->set_dim_value(batch);
  }
  return {};
}

std::vector<TensorInfo> OnnxGraph::Outputs() const {
  std::vector<TensorInfo> outputs;
  for (const auto& out : model_->graph().output()) outputs.push_back({out.name(), ShapeOf(out)});
  return outputs;
}

int64_t OnnxGraph::Opset() const {
  for (const auto& op : model_->opset_import()) {
    if (op.domain().empty() || op.domain() == "ai.onnx") return op.version();
  }
  return 0;
}

std::string OnnxGraph::Producer() const {
  std::string p = model_->producer_name();
  if (!model_->producer_version().empty()) p += " " + model_->producer_version();
  return p;
}

size_t OnnxGraph::NodeCount() const { return static_cast<size_t>(model_->graph().node_size()); }

std::map<std::string, std::string> OnnxGraph::Metadata() const {
  std::map<std::string, std::string> m;
  for (const auto& p : model_->metadata_props()) m[p.key()] = p.value();
  return m;
}

int OnnxGraph::FoldIdentityInitializers() {
  onnx::GraphProto* g = model_->mutable_graph();
  std::unordered_map<std::string, int> initializer;
  for (int i = 0; i < g->initializer_size(); ++i) initializer[g->initializer(i).name()] = i;
  std::set<std::string> outputs;
  for (const auto& out : g->output()) outputs.insert(out.name());
  int folded = 0;
  google::protobuf::RepeatedPtrField<onnx::NodeProto> kept;
  for (const auto& node : g->node()) {
    auto it = node.op_type() == "Identity" && node.input_size() == 1 && node.output_size() == 1
                  ? initializer.find(node.input(0))
                  : initializer.end();
    if (it == initializer.end() || outputs.count(node.output(0))) {
      *kept.Add() = node;
      continue;
    }
    onnx::TensorProto copy = g->initializer(it->second);
    copy.set_name(node.output(0));
    *g->add_initializer() = std::move(copy);
    initializer[node.output(0)] = g->initializer_size() - 1;
    ++folded;
  }
  g->mutable_node()->Swap(&kept);
  return folded;
}

std::optional<RawHeadCut> OnnxGraph::FindRawHead() const {
  const onnx::GraphProto& g = model_->graph();
  const GraphIndex index(g);
  RawHeadCut cut;
  // Box and class branch: Concat(Conv, Conv) on axis 1, per level.
  for (const auto& node : g.node()) {
    auto levels = JoinedLevels(g, index, node, [&](const onnx::NodeProto* n) {
      return n && n->op_type() == "Concat" && IntAttribute(*n, "axis", 0) == 1 && n->input_size() == 2 &&
             index.ConvChannels(index.Producer(g, n->input(0))) > 0 &&
             index.ConvChannels(index.Producer(g, n->input(1))) > 0;
    });
    if (levels.empty()) continue;
    const onnx::NodeProto* first = index.Producer(g, levels[0]);  // a Concat of two inputs (checked above)
    cut.box_channels = index.ConvChannels(index.Producer(g, first->input(0)));
    cut.classes = index.ConvChannels(index.Producer(g, first->input(1)));
    if (cut.box_channels % 4 != 0) continue;
    cut.levels = std::move(levels);
    break;
  }
  if (cut.levels.empty()) return std::nullopt;
  // Angle or mask-coefficient branch: Conv outputs joined the same way, as many levels.
  for (const auto& node : g.node()) {
    auto extras = JoinedLevels(g, index, node, [&](const onnx::NodeProto* n) { return index.ConvChannels(n) > 0; });
    if (extras.size() != cut.levels.size()) continue;
    cut.extra_channels = index.ConvChannels(index.Producer(g, extras[0]));
    cut.extras = std::move(extras);
    break;
  }
  // Prototypes: a 4-D graph output that does not come from the decode.
  for (const auto& out : g.output()) {
    if (ShapeOf(out).size() == 4 && !cut.extras.empty()) cut.prototypes = out.name();
  }
  return cut;
}

Status OnnxGraph::CutAt(const std::vector<std::string>& outputs) {
  onnx::GraphProto* g = model_->mutable_graph();
  const GraphIndex index(*g);
  // Shapes already known (graph outputs keep theirs).
  std::unordered_map<std::string, onnx::ValueInfoProto> known;
  for (const auto& v : g->output()) known[v.name()] = v;
  for (const auto& v : g->value_info()) known[v.name()] = v;
  std::vector<bool> needed(static_cast<size_t>(g->node_size()), false);
  std::vector<std::string> stack;
  for (const auto& name : outputs) {
    if (!index.producer.count(name) && !index.initializers.count(name)) {
      return Fail(fmt::format("cannot cut the graph at '{}': no node makes that tensor", name));
    }
    stack.push_back(name);
  }
  std::set<std::string> used;
  while (!stack.empty()) {
    std::string name = std::move(stack.back());
    stack.pop_back();
    if (!used.insert(name).second) continue;
    auto it = index.producer.find(name);
    if (it == index.producer.end() || needed[static_cast<size_t>(it->second)]) continue;
    needed[static_cast<size_t>(it->second)] = true;
    for (const auto& in : g->node(it->second).input()) stack.push_back(in);
  }
  google::protobuf::RepeatedPtrField<onnx::NodeProto> nodes;
  for (int i = 0; i < g->node_size(); ++i) {
    if (needed[static_cast<size_t>(i)]) *nodes.Add() = g->node(i);
  }
  g->mutable_node()->Swap(&nodes);
  google::protobuf::RepeatedPtrField<onnx::TensorProto> initializers;
  for (const auto& t : g->initializer()) {
    if (used.count(t.name())) *initializers.Add() = t;
  }
  g->mutable_initializer()->Swap(&initializers);
  g->clear_output();
  for (const auto& name : outputs) {
    onnx::ValueInfoProto* v = g->add_output();
    auto it = known.find(name);
    if (it != known.end() && it->second.type().tensor_type().has_shape()) {
      *v = it->second;
    } else {
      // OpenCV's importer requires a shape on every output; an empty one is enough.
      v->set_name(name);
      v->mutable_type()->mutable_tensor_type()->set_elem_type(onnx::TensorProto::FLOAT);
      v->mutable_type()->mutable_tensor_type()->mutable_shape();
    }
  }
  return {};
}

std::string OnnxGraph::Serialize() const { return model_->SerializeAsString(); }

}  // namespace graspkit::infer
