// Work counters, summed over pixels, tiles and workers. Counted per pixel
// into the tile's own counters, so a tile's work is known exactly wherever
// it was rendered (a thread, a worker, a journal record).
#pragma once

#include <algorithm>
#include <cstdint>

namespace bdlc {

struct RenderCounters {
  uint64_t camera_samples = 0;
  uint64_t rays = 0;         // closest-hit queries
  uint64_t shadow_rays = 0;  // any-hit queries
  uint64_t nonfinite_samples = 0;
  // Lightcut methods: cuts (one per pixel, or per VPS), their summed and
  // largest sizes in pairs, those stopped by max_cut, pairs evaluated,
  // sensor points (VPSs) made, eye subpaths that pruning ended (bdlc).
  uint64_t cuts = 0;
  uint64_t cut_total = 0;
  uint64_t cut_max = 0;
  uint64_t cuts_at_max = 0;
  uint64_t pairs = 0;
  uint64_t sensor_points = 0;
  uint64_t pruned_subpaths = 0;
  // Rays that met a medium transition from a side whose medium was not
  // theirs (a scene's interior/exterior that disagree): they carry no
  // light on, as in Mitsuba 0.6. Shipped scenes have none.
  uint64_t medium_inconsistencies = 0;

  RenderCounters& operator+=(const RenderCounters& o) {
    camera_samples += o.camera_samples;
    rays += o.rays;
    shadow_rays += o.shadow_rays;
    nonfinite_samples += o.nonfinite_samples;
    cuts += o.cuts;
    cut_total += o.cut_total;
    cut_max = std::max(cut_max, o.cut_max);
    cuts_at_max += o.cuts_at_max;
    pairs += o.pairs;
    sensor_points += o.sensor_points;
    pruned_subpaths += o.pruned_subpaths;
    medium_inconsistencies += o.medium_inconsistencies;
    return *this;
  }
  bool operator==(const RenderCounters&) const = default;
};

}  // namespace bdlc
