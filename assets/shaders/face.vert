#version 330 core
// The face: positions and normals in head space (mm), per-vertex colour and material.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
layout(location = 3) in float material;

uniform mat4 view_projection;
uniform mat4 model;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_colour;
out vec3 v_local;
flat out int v_material;

void main() {
  vec4 world = model * vec4(position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(model) * normal;
  v_colour = colour;
  v_local = position;
  v_material = int(material + 0.5);
  gl_Position = view_projection * world;
}
