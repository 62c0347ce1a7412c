#version 330 core
// The face: positions and normals in head space (mm), per-vertex colour and
// material. What depends on the material alone (how shiny, which eyeball) is
// worked out here, once a vertex, so that the fragment shader has no branches
// (a software renderer runs every branch for every pixel).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
layout(location = 3) in float material;

uniform mat4 view_projection;
uniform mat4 model;
uniform vec3 eye_centre[2];  // eyeball centres, head space
uniform vec3 eye_forward[2];

out vec3 v_world;
out vec3 v_normal;
out vec3 v_colour;
out vec3 v_from_eye_centre;    // eyes: from the nearer eyeball's centre, head space
flat out vec3 v_eye_forward;   // eyes: that eyeball's forward axis; others: none
flat out vec3 v_shine;         // shininess, specular strength, 1 for the dark cavity

const int kLip = 1, kEye = 2, kTeeth = 3, kTongue = 4, kCavity = 5, kHair = 6;

void main() {
  vec4 world = model * vec4(position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(model) * normal;
  v_colour = colour;
  int m = int(material + 0.5);
  int e = distance(position, eye_centre[0]) < distance(position, eye_centre[1]) ? 0 : 1;
  v_from_eye_centre = position - eye_centre[e];
  v_eye_forward = m == kEye ? eye_forward[e] : vec3(0.0);
  vec2 shine = vec2(12.0, 0.06);
  if (m == kEye) shine = vec2(60.0, 0.5);
  else if (m == kLip) shine = vec2(24.0, 0.15);
  else if (m == kTeeth) shine = vec2(40.0, 0.3);
  else if (m == kTongue) shine = vec2(30.0, 0.25);
  else if (m == kHair) shine = vec2(8.0, 0.03);
  v_shine = vec3(shine, m == kCavity ? 1.0 : 0.0);
  gl_Position = view_projection * world;
}
