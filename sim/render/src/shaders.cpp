#include "shaders.hpp"

#include "noise_texture.hpp"

#include <vector>

namespace agarre::sim::detail {
namespace {

// Each source is compiled after "#version 330 core" and the variant's defines:
//   TEXTURE_KIND  0 none, 1 checker, 2 value noise (TextureKind)
//   SPECULAR      0 or 1
//   NOISE_PERIOD_CELLS  kValueNoisePeriodCells (the baked value-noise texture's period)
// Positions and normals are in the mesh frame; the matrices are computed in double on the CPU
// (clip_from_mesh = clip_from_camera camera_from_world world_from_mesh) so that a far world
// origin costs no float precision. The diffuse term is computed per vertex: with a directional
// light and flat faces (the meshes' normals, duplicated at creases) it is constant on a face,
// so this is exact there and saves most of the per-fragment work; smooth normals get Gouraud
// shading. Both sides are computed, the fragment picks by gl_FrontFacing (two-sided lighting).
// The texture coordinates are affine on a face: interpolating them is exact too.
constexpr const char* kVertexShader = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 clip_from_mesh;
uniform mat4 world_from_mesh;
uniform mat4 camera_from_mesh;
uniform vec3 light_towards;  // unit, from the surface towards the light
out float diffuse_front;
out float diffuse_back;
out float camera_z;
#if TEXTURE_KIND != 0
uniform int texture_in_mesh;
uniform vec2 texture_offset;
uniform float texture_scale;
out vec2 texture_xy;
#endif
#if SPECULAR
out vec3 world_position;
out vec3 world_normal;
#endif
void main() {
  vec4 p = vec4(position, 1.0);
  vec3 world = (world_from_mesh * p).xyz;
  vec3 n = normalize(mat3(world_from_mesh) * normal);  // a rotation: no inverse transpose needed
  float d = dot(n, light_towards);
  diffuse_front = max(d, 0.0);
  diffuse_back = max(-d, 0.0);
  camera_z = (camera_from_mesh * p).z;
#if TEXTURE_KIND != 0
  texture_xy = ((texture_in_mesh != 0 ? position.xy : world.xy) + texture_offset) / texture_scale;
#endif
#if SPECULAR
  world_position = world;
  world_normal = n;
#endif
  gl_Position = clip_from_mesh * p;
}
)";

// material.hpp gives the shading formula.
constexpr const char* kShadeFragmentShader = R"(
in float diffuse_front;
in float diffuse_back;
uniform float albedo;
uniform float light_intensity;
uniform float ambient;
uniform float exposure;
layout(location = 0) out float grey;
#if TEXTURE_KIND != 0
in vec2 texture_xy;
uniform float texture_contrast;
#endif
#if TEXTURE_KIND == 1
float pattern(vec2 p) { return float((int(floor(p.x)) + int(floor(p.y))) & 1); }
#elif TEXTURE_KIND == 2
// One period of the value noise, baked once (noise_texture.hpp); p is in cells.
uniform sampler2D noise_texture;
float pattern(vec2 p) { return texture(noise_texture, p * (1.0 / NOISE_PERIOD_CELLS)).r; }
#endif
#if SPECULAR
in vec3 world_position;
in vec3 world_normal;
uniform float specular;
uniform float shininess;
uniform vec3 light_towards;
uniform vec3 camera_position;
#endif
void main() {
  float diffuse = gl_FrontFacing ? diffuse_front : diffuse_back;
  float a = albedo;
#if TEXTURE_KIND != 0
  a *= 1.0 - texture_contrast * (1.0 - pattern(texture_xy));
#endif
  float highlight = 0.0;
#if SPECULAR
  if (diffuse > 0.0) {
    vec3 n = normalize(world_normal);
    if (!gl_FrontFacing) n = -n;
    vec3 h = normalize(light_towards + normalize(camera_position - world_position));
    highlight = specular * pow(max(dot(n, h), 0.0), shininess);
  }
#endif
  grey = exposure * (a * (ambient + light_intensity * diffuse) + light_intensity * highlight);
}
)";

// camera_z is affine on a triangle, so perspective-correct interpolation gives it exactly.
constexpr const char* kIdFragmentShader = R"(
in float camera_z;
uniform uint mask_id;
layout(location = 0) out float depth_m;
layout(location = 1) out uint mask;
void main() {
  depth_m = camera_z;
  mask = mask_id;
}
)";

GLuint compile(const GlFunctions& gl, GLenum type, const std::string& defines, const char* body, const char* name,
               std::string* error) {
  const GLuint shader = gl.CreateShader(type);
  const std::string header = "#version 330 core\n" + defines;
  const char* sources[] = {header.c_str(), body};
  gl.ShaderSource(shader, 2, sources, nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  gl.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  gl.DeleteShader(shader);
  *error = std::string("the ") + name + " shader does not compile: " + log.data();
  return 0;
}

GLuint link(const GlFunctions& gl, const std::string& defines, const char* fragment_body, const char* name,
            std::string* error) {
  const GLuint vertex = compile(gl, GL_VERTEX_SHADER, defines, kVertexShader, "vertex", error);
  if (vertex == 0) return 0;
  const GLuint fragment = compile(gl, GL_FRAGMENT_SHADER, defines, fragment_body, name, error);
  if (fragment == 0) {
    gl.DeleteShader(vertex);
    return 0;
  }
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, vertex);
  gl.AttachShader(program, fragment);
  gl.LinkProgram(program);
  gl.DeleteShader(vertex);  // flagged; freed with the program
  gl.DeleteShader(fragment);
  GLint ok = GL_FALSE;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == GL_TRUE) return program;
  GLint length = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  gl.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  gl.DeleteProgram(program);
  *error = std::string("the ") + name + " program does not link: " + log.data();
  return 0;
}

TransformUniforms transform_uniforms(const GlFunctions& gl, GLuint program) {
  return {gl.GetUniformLocation(program, "clip_from_mesh"), gl.GetUniformLocation(program, "world_from_mesh"),
          gl.GetUniformLocation(program, "camera_from_mesh")};
}

}  // namespace

int shade_variant(const Material& material) {
  return static_cast<int>(material.texture.kind) * 2 + (material.specular > 0.0 ? 1 : 0);
}

std::string build_id_program(const GlFunctions& gl, Programs& programs) {
  std::string error;
  programs.id.program = link(gl, "#define TEXTURE_KIND 0\n#define SPECULAR 0\n", kIdFragmentShader, "depth and mask", &error);
  if (programs.id.program == 0) return error;
  programs.id.transform = transform_uniforms(gl, programs.id.program);
  programs.id.mask_id = gl.GetUniformLocation(programs.id.program, "mask_id");
  return {};
}

std::string ensure_shade_program(const GlFunctions& gl, Programs& programs, const Material& material) {
  ShadeProgram& s = programs.shade[static_cast<std::size_t>(shade_variant(material))];
  if (s.program != 0) return {};
  const std::string defines = "#define TEXTURE_KIND " + std::to_string(static_cast<int>(material.texture.kind)) +
                              "\n#define SPECULAR " + (material.specular > 0.0 ? "1" : "0") +
                              "\n#define NOISE_PERIOD_CELLS " + std::to_string(kValueNoisePeriodCells) + ".0\n";
  std::string error;
  if (material.texture.kind == TextureKind::value_noise && programs.noise_texture == 0) {
    programs.noise_texture = make_noise_texture(gl, &error);
    if (programs.noise_texture == 0) return error;
  }
  s.program = link(gl, defines, kShadeFragmentShader, "shading", &error);
  if (s.program == 0) return error;
  auto at = [&](const char* name) { return gl.GetUniformLocation(s.program, name); };
  s.transform = transform_uniforms(gl, s.program);
  s.albedo = at("albedo");  // a uniform a variant does not use has location -1: setting it is a no-op
  s.texture_contrast = at("texture_contrast");
  s.texture_scale = at("texture_scale");
  s.texture_offset = at("texture_offset");
  s.texture_in_mesh = at("texture_in_mesh");
  s.specular = at("specular");
  s.shininess = at("shininess");
  s.light_towards = at("light_towards");
  s.light_intensity = at("light_intensity");
  s.ambient = at("ambient");
  s.exposure = at("exposure");
  s.camera_position = at("camera_position");
  return {};
}

void delete_programs(const GlFunctions& gl, Programs& programs) {
  for (ShadeProgram& s : programs.shade) {
    if (s.program != 0) gl.DeleteProgram(s.program);
  }
  if (programs.id.program != 0) gl.DeleteProgram(programs.id.program);
  if (programs.noise_texture != 0) gl.DeleteTextures(1, &programs.noise_texture);
  programs = {};
}

}  // namespace agarre::sim::detail
