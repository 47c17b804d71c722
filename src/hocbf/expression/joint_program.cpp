#include "hocbf/expression/joint_program.hpp"

#include <cstring>
#include <map>
#include <tuple>

namespace hocbf::expression {
namespace {

// One value of the joined graph: an operation on earlier nodes (a and b,
// -1 when unused) or a push (index, value). Nodes are made in an order in
// which every operand comes before its reader.
struct Node {
  Op op = Op::kConstant;
  int a = -1, b = -1;
  std::int32_t index = 0;
  double value = 0.0;
};

using NodeKey = std::tuple<int, int, int, std::int32_t, std::uint64_t>;

std::uint64_t bits_of(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);  // -0.0 and 0.0 stay apart, as do NaN payloads
  return bits;
}

class Graph {
 public:
  int intern(const Node& n) {
    const NodeKey key{static_cast<int>(n.op), n.a, n.b, n.index, bits_of(n.value)};
    const auto found = ids_.find(key);
    if (found != ids_.end()) return found->second;
    nodes_.push_back(n);
    const int id = static_cast<int>(nodes_.size()) - 1;
    ids_.emplace(key, id);
    return id;
  }
  const std::vector<Node>& nodes() const { return nodes_; }

 private:
  std::vector<Node> nodes_;
  std::map<NodeKey, int> ids_;
};

// The program's value as a node of G (the program is well formed: the
// parser made it).
int add_program(const Program& program, Graph& g) {
  std::vector<int> stack;
  for (const Instruction& in : program.code) {
    Node n;
    n.op = in.op;
    if (is_push(in.op)) {
      if (in.op == Op::kConstant) n.value = in.value;
      if (in.op == Op::kState || in.op == Op::kInput || in.op == Op::kParameter) {
        n.index = in.slot;
      }
    } else if (is_binary(in.op)) {
      n.b = stack.back();
      stack.pop_back();
      n.a = stack.back();
      stack.pop_back();
    } else {
      n.a = stack.back();
      stack.pop_back();
    }
    stack.push_back(g.intern(n));
  }
  return stack.back();
}

}  // namespace

std::optional<JointProgram> join_programs(const std::vector<const Program*>& programs) {
  Graph graph;
  std::vector<int> outputs;
  for (const Program* p : programs) outputs.push_back(add_program(*p, graph));
  const std::vector<Node>& nodes = graph.nodes();
  const int count = static_cast<int>(nodes.size());

  // The cosine that shares its argument with a sine is made by the sine's
  // step (whichever of the two came first: both read only that argument).
  std::map<int, int> sine_of, cosine_of;  // argument -> node
  for (int i = 0; i < count; ++i) {
    if (nodes[i].op == Op::kSin) sine_of[nodes[i].a] = i;
    if (nodes[i].op == Op::kCos) cosine_of[nodes[i].a] = i;
  }
  std::vector<int> partner(count, -1);  // a fused sine's cosine, and back
  for (const auto& [argument, sine] : sine_of) {
    const auto c = cosine_of.find(argument);
    if (c == cosine_of.end()) continue;
    partner[sine] = c->second;
    partner[c->second] = sine;
  }

  // The order of the steps: node order, a fused pair at the first of its two.
  std::vector<int> order;
  std::vector<int> step_of(count, -1);
  for (int i = 0; i < count; ++i) {
    if (partner[i] >= 0 && partner[i] < i) {
      step_of[i] = step_of[partner[i]];
      continue;
    }
    step_of[i] = static_cast<int>(order.size());
    order.push_back(i);
  }
  // The last step that reads each node (outputs: never freed).
  const int steps = static_cast<int>(order.size());
  std::vector<int> last_read(count, -1);
  for (int i = 0; i < count; ++i) {
    for (int operand : {nodes[i].a, nodes[i].b}) {
      if (operand >= 0) last_read[operand] = std::max(last_read[operand], step_of[i]);
    }
  }
  for (int o : outputs) last_read[o] = steps;

  JointProgram joint;
  std::vector<std::int32_t> slot(count, -1);
  std::vector<std::int32_t> free_slots;
  int used = 0;
  auto take = [&]() -> std::int32_t {
    if (!free_slots.empty()) {
      const std::int32_t s = free_slots.back();
      free_slots.pop_back();
      return s;
    }
    return used++;
  };
  for (int k = 0; k < steps; ++k) {
    const int i = order[static_cast<std::size_t>(k)];
    const Node& n = nodes[static_cast<std::size_t>(i)];
    JointStep s;
    s.op = n.op;
    s.index = n.index;
    s.value = n.value;
    s.a = n.a >= 0 ? slot[static_cast<std::size_t>(n.a)] : -1;
    s.b = n.b >= 0 ? slot[static_cast<std::size_t>(n.b)] : -1;
    // The operands read for the last time free their slots first: a step
    // computes its value before it writes it, so it may write over them.
    for (int operand : {n.a, n.b}) {
      if (operand >= 0 && last_read[static_cast<std::size_t>(operand)] == k &&
          slot[static_cast<std::size_t>(operand)] >= 0) {
        free_slots.push_back(slot[static_cast<std::size_t>(operand)]);
        slot[static_cast<std::size_t>(operand)] = -1;  // freed once (a * a reads it twice)
      }
    }
    const int cosine = partner[static_cast<std::size_t>(i)];
    if (cosine >= 0) {
      // Written from the sine's step: the pair as kSin with out_cos.
      const int sine = n.op == Op::kSin ? i : cosine;
      const int cos_node = n.op == Op::kSin ? cosine : i;
      s.op = Op::kSin;
      slot[static_cast<std::size_t>(sine)] = take();
      slot[static_cast<std::size_t>(cos_node)] = take();
      s.out = slot[static_cast<std::size_t>(sine)];
      s.out_cos = slot[static_cast<std::size_t>(cos_node)];
    } else {
      slot[static_cast<std::size_t>(i)] = take();
      s.out = slot[static_cast<std::size_t>(i)];
    }
    // A value nobody reads (never: every node is an operand or an output)
    // would hold its slot to the end; harmless.
    joint.steps.push_back(s);
    if (used > kMaxJointSlots) return std::nullopt;
  }
  for (int o : outputs) joint.outputs.push_back(slot[static_cast<std::size_t>(o)]);
  joint.slots = used;
  return joint;
}

}  // namespace hocbf::expression
