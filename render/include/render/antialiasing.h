// Whether a rendered face's edges are antialiased. 4× multisampling resolves
// the geometry's edges exactly and is nearly free on a GPU; on Mesa's software
// renderer it costs 2.6 × the frame (26 ms against 9.9 ms for the face at
// 1280×720 here, tests/bench/bench_render.cpp), and a post-process (FXAA) cost
// as much there because llvmpipe runs every pixel through the whole shader.
// Offline rendering always multisamples; the live face does so on a GPU and
// goes without on software OpenGL, where it would not keep 60 fps.
#pragma once

namespace speechface::render {

enum class Antialiasing { kMultisample4, kNone };

// True when the current GL context is a software renderer (llvmpipe,
// softpipe, swrast): no GPU to multisample cheaply. GL thread only.
bool software_renderer();

// The live face's choice for the current context.
inline Antialiasing live_antialiasing() {
  return software_renderer() ? Antialiasing::kNone : Antialiasing::kMultisample4;
}

}  // namespace speechface::render
