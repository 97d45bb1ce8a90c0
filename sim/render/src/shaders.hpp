// The GLSL 3.30 programs of the renderer: shading (the grey image, multisampled), one variant
// per texture kind and highlight (llvmpipe runs the code of an untaken branch on every fragment,
// so each material gets only what it uses), and ids (depth along the optical axis and mask id,
// single-sampled so the mask is not blended at edges).
#pragma once

#include <array>
#include <string>

#include "agarre/sim/material.hpp"

#include "gl_functions.hpp"

namespace agarre::sim::detail {

// Uniforms both programs share (one vertex shader).
struct TransformUniforms {
  GLint clip_from_mesh = -1;
  GLint world_from_mesh = -1;
  GLint camera_from_mesh = -1;
};

struct ShadeProgram {
  GLuint program = 0;
  TransformUniforms transform;
  GLint albedo = -1, texture_contrast = -1, texture_scale = -1, texture_offset = -1, texture_in_mesh = -1,
        specular = -1, shininess = -1;
  GLint light_towards = -1, light_intensity = -1, ambient = -1, exposure = -1, camera_position = -1;
};

struct IdProgram {
  GLuint program = 0;
  TransformUniforms transform;
  GLint mask_id = -1;
};

struct Programs {
  std::array<ShadeProgram, 6> shade;  // by shade_variant(); built on first use
  IdProgram id;
  GLuint noise_texture = 0;  // the baked value noise, on texture unit 0; made with the first such material
};

// Which shading variant a material needs: texture kind x (specular > 0).
int shade_variant(const Material& material);

// Compiles and links the id program; on failure returns the sentence with the driver's log.
std::string build_id_program(const GlFunctions& gl, Programs& programs);
// Builds the material's shading variant if it is not built yet.
std::string ensure_shade_program(const GlFunctions& gl, Programs& programs, const Material& material);
void delete_programs(const GlFunctions& gl, Programs& programs);

}  // namespace agarre::sim::detail
