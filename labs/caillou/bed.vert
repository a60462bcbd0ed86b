#version 330 core
// The river bed: a flat plane under the water (world space).
layout(location = 0) in vec3 a_position;

uniform mat4 u_model;
uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_pos_world;

void main()
{
    vec4 world = u_model * vec4(a_position, 1.0);
    v_pos_world = world.xyz;
    gl_Position = u_projection * u_view * world;
}
