// SPDX-License-Identifier: MIT
// Composition: one_of (one child, chosen by weight) and some_of (k children). Children
// keep their own p; a plain list of transforms needs no node (each applies with its p).
#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "augment/registry.h"

namespace graspkit::augment {

namespace {

class Composition : public Transform {
 public:
  std::vector<std::unique_ptr<Transform>>* children() override { return &children_; }
  Status Check(const std::string& where) const override {
    if (children_.empty()) return FailAt(where + ".transforms", "needs at least one transform");
    return {};
  }

 protected:
  std::vector<std::unique_ptr<Transform>> children_;
};

class OneOf : public Composition {
 public:
  std::string type() const override { return "one_of"; }
  void Describe(ParamList&) override {}
  Status Check(const std::string& where) const override {
    GRASPKIT_RETURN_IF_ERROR(Composition::Check(where));
    double total = 0;
    for (const auto& child : children_) total += child->weight;
    if (total <= 0) return FailAt(where + ".transforms", "the weights of the transforms must not all be 0");
    return {};
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    double total = 0;
    for (const auto& child : children_) total += child->weight;
    double pick = rng.Uniform(0, total);
    for (const auto& child : children_) {
      pick -= child->weight;
      if (pick < 0 || &child == &children_.back()) {
        child->MaybeDraw(rng, context);
        return;
      }
    }
  }
};

class SomeOf : public Composition {
 public:
  std::string type() const override { return "some_of"; }
  void Describe(ParamList& list) override {
    list.Interval("n", &n_, 0, 1000, "how many of the transforms to apply, a whole-number range");
    list.Flag("random_order", &random_order_, "apply the chosen ones in random order (else in list order)");
  }
  Status Check(const std::string& where) const override {
    GRASPKIT_RETURN_IF_ERROR(Composition::Check(where));
    if (n_.hi > static_cast<double>(children_.size()))
      return FailAt(where + ".n", fmt::format("must not exceed the number of transforms ({}), got [{}, {}]", children_.size(), n_.lo, n_.hi));
    if (std::ceil(n_.lo) > std::floor(n_.hi))
      return FailAt(where + ".n", fmt::format("must contain a whole number, got [{}, {}]", n_.lo, n_.hi));
    return {};
  }
  void Draw(RandomStream& rng, PlanContext& context) const override {
    const auto k = static_cast<size_t>(rng.UniformInt(static_cast<int64_t>(std::ceil(n_.lo)), static_cast<int64_t>(std::floor(n_.hi))));
    std::vector<size_t> order(children_.size());
    std::iota(order.begin(), order.end(), 0);
    for (size_t i = 0; i < k; ++i)  // partial Fisher-Yates: the first k are a uniform choice
      std::swap(order[i], order[static_cast<size_t>(rng.UniformInt(static_cast<int64_t>(i), static_cast<int64_t>(order.size() - 1)))]);
    order.resize(k);
    if (!random_order_) std::sort(order.begin(), order.end());
    for (size_t i : order) children_[i]->MaybeDraw(rng, context);
  }

 private:
  Range n_{1, 1};
  bool random_order_ = false;
};

}  // namespace

TransformTable CompositionTransforms() {
  return {{"one_of", FactoryOf<OneOf>()}, {"some_of", FactoryOf<SomeOf>()}};
}

}  // namespace graspkit::augment
