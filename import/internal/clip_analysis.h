#pragma once
// What the clip builder works out about a clip besides its channels: its length bound, its
// key rate (timeline steps and export grid) and where it animates scale. Internal.

#include <algorithm>
#include <string>
#include <vector>

#include "core/animation.h"
#include "core/report.h"
#include "import/import_report.h"
#include "import/import_scene.h"

namespace import::internal {

// Keys of equal time keep the last one (cubic-spline channels their whole triple).
template <class V>
void dropRepeatedTimes(core::Channel<V>& c) {
    const size_t per = c.interpolation == core::ChannelInterpolation::CubicSpline ? 3 : 1;
    size_t kept = 0;
    for (size_t k = 0; k < c.times.size(); ++k) {
        if (kept > 0 && c.times[kept - 1] == c.times[k]) --kept;  // overwritten by key k
        c.times[kept] = c.times[k];
        for (size_t i = 0; i < per && per * k + i < c.values.size(); ++i)
            c.values[per * kept + i] = c.values[per * k + i];
        ++kept;
    }
    c.times.resize(kept);
    c.values.resize(std::min(c.values.size(), kept * per));
}

// False with a warning ("clip 'X' lasts ... s; skipped") when clip.durationSeconds is not
// finite or exceeds kMaxClipSeconds: such times come from broken files (a mutated key time
// of 1e30 ticks), and the key grid below must stay bounded.
bool checkClipLength(const ClipReport& clip, core::Report& report, const std::string& file);

// The clip's key rate: ImportOptions::keyRate when set, else the rate of the grid all its
// keys lie on (within 0.1 % of a frame, or 1 % of a whole rate; sparse grids raised to a
// multiple >= 24/s; at most 240/s), else kDefaultClipKeyRate; lowered (warning) when the grid
// times the joints would exceed ImportOptions::maxClipSamples. Sets clip.keyRate and
// clip.keyRateFromKeys. `raw` has its channels (seconds from 0) and duration.
float chooseKeyRate(const core::RawClip& raw, const ImportOptions& options, ClipReport& clip,
                    core::Report& report, const std::string& file);

// Fills clip.scaledNodes, firstScaledNode and nonUniformScale from the clip's nodes.
void describeScale(const std::vector<core::ClipNode>& nodes, ClipReport& clip);

}  // namespace import::internal
