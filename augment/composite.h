// SPDX-License-Identifier: MIT
// Composite scenes: labelled cutouts pasted, turned, scaled, mirrored and recoloured, onto
// background photos, stacked with their labels reduced to what stays visible, and a
// stacking graph recording which object lies on which (docs/synthesis.md).
#pragma once

#include <cstdint>
#include <vector>

#include "augment/composite_background.h"
#include "augment/composite_config.h"
#include "augment/composite_scene.h"
#include "augment/cutout.h"
#include "core/error.h"
#include "core/random.h"
#include "core/report.h"

namespace graspkit::augment {

class SceneMaker {
 public:
  // Checks the configuration against the sources: class_weights must name classes the
  // cutouts have, and every cutout at the smallest scale must fit on every background.
  // `cutouts` and `backgrounds` must outlive the maker.
  static Result<SceneMaker> Create(const std::vector<Cutout>& cutouts, const BackgroundSet& backgrounds,
                                   CompositeConfig config);

  const CompositeConfig& config() const { return config_; }

  // Scene number `index`, drawn from its own stream (config.seed, "composite", index): the
  // same scene whatever the thread or the order scenes are made in. Names the background
  // used in `background`. Fails only when a background cannot be read.
  Result<Scene> Make(uint64_t index, std::string& background, Report& report) const;

 private:
  SceneMaker(const std::vector<Cutout>& cutouts, const BackgroundSet& backgrounds, CompositeConfig config);
  const Cutout& DrawCutout(RandomStream& rng) const;
  void AddObject(SceneStack& stack, const Background& background, RandomStream& rng, Report& report) const;

  const std::vector<Cutout>* cutouts_;
  const BackgroundSet* backgrounds_;
  CompositeConfig config_;
  std::vector<std::vector<size_t>> by_class_;  // cutout indices of each class drawn from
  std::vector<double> class_weights_;          // same order
};

}  // namespace graspkit::augment
