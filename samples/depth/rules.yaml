# graspkit grasp rules (docs/depth.md "Rules"): the fetch robot's per-class grasp points.
default: {rule: top}
band_m: 0.006          # the upper surface: points within 6 mm of the top
prior_weight: 1.0      # pick order key = mean height - prior_weight * prior_sigma_m
classes:
  bottle: {rule: top}
  flashlight: {rule: top}
  pill_bottle: {rule: top}
  box: {rule: top}
  cup: {rule: top}
  mug: {rule: handle}
  bowl: {rule: rim}
