#version 330 core
// Skin with soft key and fill lights and a little sheen; eyes get an iris and a
// pupil around their forward axis; the mouth cavity stays dark. No branches:
// the material's numbers come from the vertex shader (face.vert).
in vec3 v_world;
in vec3 v_normal;
in vec3 v_colour;
in vec3 v_from_eye_centre;
flat in vec3 v_eye_forward;
flat in vec3 v_shine;

uniform vec3 eye_position;
out vec4 colour;

const vec3 kKey = vec3(0.39036, 0.48795, 0.78072);    // normalize(0.4, 0.5, 0.8)
const vec3 kFill = vec3(-0.76822, 0.12804, 0.64018);  // normalize(-0.6, 0.1, 0.5)

void main() {
  vec3 n = normalize(v_normal);
  vec3 to_eye = normalize(eye_position - v_world);
  float n_eye = dot(n, to_eye);
  n *= sign(n_eye) + float(n_eye == 0.0);  // inside surfaces (cavity) lit from the viewer
  n_eye = abs(n_eye);
  // Eyes: the pupil and the iris by the angle from the eyeball's axis (0 elsewhere).
  float c = dot(normalize(v_from_eye_centre), v_eye_forward);
  vec3 iris = mix(vec3(0.20, 0.28, 0.36), vec3(0.35, 0.45, 0.52), clamp((c - 0.86) / 0.095, 0.0, 1.0));
  vec3 base = c > 0.955 ? vec3(0.02) : (c > 0.86 ? iris : v_colour);
  float diffuse = max(dot(n, kKey), 0.0) * 0.75 + max(dot(n, kFill), 0.0) * 0.3;
  float r = 1.0 - n_eye;
  float rim = r * r * r * 0.15;
  float spec = pow(max(dot(reflect(-kKey, n), to_eye), 0.0), v_shine.x) * v_shine.y;
  vec3 lit = base * (0.22 + diffuse + rim) + vec3(spec);
  colour = vec4(mix(lit, base * 0.6, v_shine.z), 1.0);
}
