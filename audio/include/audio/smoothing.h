// The 50 ms mean filter applied to predicted trajectories (§4, Figure 3).
// The window is centred and odd: 2·floor(ms·fps / 2000) + 1 frames, so 50 ms at
// 60 fps averages frames k−1, k, k+1. Near the ends the window shrinks to the
// frames that exist. 0 ms leaves the input as it is. A causal model's filter
// trails instead: the window ends at frame k (k−2, k−1, k), as live.
#pragma once

#include "audio/matrix.h"

namespace speechface::audio {

int smoothing_window_frames(double smooth_ms, int frames_per_s);
Matrix mean_filter(const Matrix& frames, int window_frames, bool trailing = false);

}  // namespace speechface::audio
