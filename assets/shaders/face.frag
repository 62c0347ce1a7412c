#version 330 core
// Skin with soft key and fill lights and a little sheen; eyes get an iris and a
// pupil around their forward axis; the mouth cavity stays dark.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_colour;
in vec3 v_local;
flat in int v_material;

uniform vec3 eye_position;
uniform vec3 eye_centre[2];  // eyeball centres, head space
uniform vec3 eye_forward[2];
out vec4 colour;

const int kLip = 1, kEye = 2, kTeeth = 3, kTongue = 4, kCavity = 5, kHair = 6;

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(eye_position - v_world);
  if (dot(n, to_eye) < 0.0) n = -n;  // inside surfaces (cavity) lit from the viewer
  vec3 base = v_colour;
  float shininess = 12.0, spec_strength = 0.06;
  if (v_material == kEye) {
    int e = distance(v_local, eye_centre[0]) < distance(v_local, eye_centre[1]) ? 0 : 1;
    float c = dot(normalize(v_local - eye_centre[e]), eye_forward[e]);
    if (c > 0.955) base = vec3(0.02);                       // pupil
    else if (c > 0.86) base = mix(vec3(0.20, 0.28, 0.36), vec3(0.35, 0.45, 0.52), (c - 0.86) / 0.095);  // iris
    shininess = 60.0; spec_strength = 0.5;
  } else if (v_material == kLip) { shininess = 24.0; spec_strength = 0.15; }
  else if (v_material == kTeeth) { shininess = 40.0; spec_strength = 0.3; }
  else if (v_material == kTongue) { shininess = 30.0; spec_strength = 0.25; }
  else if (v_material == kHair) { shininess = 8.0; spec_strength = 0.03; }
  if (v_material == kCavity) { colour = vec4(base * 0.6, 1.0); return; }
  vec3 key = normalize(vec3(0.4, 0.5, 0.8));
  vec3 fill = normalize(vec3(-0.6, 0.1, 0.5));
  float diffuse = max(dot(n, key), 0.0) * 0.75 + max(dot(n, fill), 0.0) * 0.3;
  float rim = pow(1.0 - max(dot(n, to_eye), 0.0), 3.0) * 0.15;
  float spec = pow(max(dot(reflect(-key, n), to_eye), 0.0), shininess) * spec_strength;
  vec3 c = base * (0.22 + diffuse) + vec3(spec) + vec3(rim) * base;
  colour = vec4(c, 1.0);
}
