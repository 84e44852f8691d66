#include "gl_program.h"

#include "raster/shadow_maps.h"

#include <valgus/error.h>

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace valgus::bench {

namespace {

// The lecture's local illumination in world space, l towards the light and
// v towards the eye. Compiled into the stage that lights: the vertex shader
// for flat and Gouraud, the fragment shader for Phong shading.
const char* const kIlluminate = R"(
uniform vec3 eye;
uniform vec3 ambient;  // A
uniform vec3 k_a;
uniform vec3 k_d;
uniform vec3 k_s;
uniform float shininess;  // n
uniform vec3 emission;    // E
#if NUM_LIGHTS > 0
uniform vec3 light_color[NUM_LIGHTS];        // L
uniform vec3 light_position[NUM_LIGHTS];     // point, spot
uniform vec3 light_direction[NUM_LIGHTS];    // directional: travel; spot: axis s
uniform vec3 light_attenuation[NUM_LIGHTS];  // c0, c1, c2
uniform float light_exponent[NUM_LIGHTS];
uniform float light_cos_cutoff[NUM_LIGHTS];
#endif

#if NUM_MAPS > 0
// valgus's shadow-map lookup (src/raster/shadow_maps.cpp, docs/design.md
// "Shadow maps"): the point moved towards the light by the constant plus
// slope-scaled bias, then 3 x 3 bilinear depth comparisons one texel apart
// (each a 2 x 2 hardware comparison), their mean the visible fraction.
// The slope is taken from the shading normal (valgus: the geometric one).
uniform sampler2DArrayShadow shadow_maps;
uniform mat4 map_view_projection[NUM_MAPS];
uniform vec2 map_texel[NUM_MAPS];  // a texel's world width: x + y w
uniform float map_size;

float shadow_visibility(int i, vec3 P, vec3 n, vec3 l) {
  if (LIGHT_MAP[i] < 0) return 1.0;
  int layer = LIGHT_MAP[i];
  if (LIGHT_MAPS[i] == 6) {  // the cube face of the major axis of P - light
    vec3 d = P - light_position[i], a = abs(d);
    layer += a.x >= a.y && a.x >= a.z ? (d.x >= 0.0 ? 0 : 1) : (a.y >= a.z ? (d.y >= 0.0 ? 2 : 3) : (d.z >= 0.0 ? 4 : 5));
  }
  float c = dot(n, l);
  float slope = c > 0.0 ? min(sqrt(max(0.0, 1.0 - c * c)) / c, MAX_SLOPE) : MAX_SLOPE;
  mat4 vp = map_view_projection[layer];
  float w = (vp * vec4(P, 1.0)).w;
  float bias = (map_texel[layer].x + map_texel[layer].y * w) * (CONSTANT_BIAS + SLOPE_BIAS * slope);
  vec4 clip = vp * vec4(P + bias * l, 1.0);
  if (clip.w <= 0.0) return 1.0;
  vec3 win = clip.xyz / clip.w * 0.5 + 0.5;
  float lit = 0.0;
  for (int y = -1; y <= 1; ++y)
    for (int x = -1; x <= 1; ++x)
      lit += texture(shadow_maps, vec4(win.xy + vec2(x, y) / map_size, float(layer), win.z));
  return lit / 9.0;
}
#endif

// x^y with C's pow at x = 0 (0^0 = 1, else 0): GLSL leaves pow(0, y) undefined.
float power(float x, float y) {
  return y == 0.0 ? 1.0 : (x > 0.0 ? pow(x, y) : 0.0);
}

vec3 illuminate(vec3 P, vec3 n) {
  vec3 v = normalize(eye - P);
  vec3 I = k_a * ambient + emission;
#if NUM_LIGHTS > 0
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    vec3 l;
    float f = 1.0;  // f_att * spot
    if (LIGHT_TYPE[i] == DIRECTIONAL) {
      l = -light_direction[i];
    } else {
      vec3 to_light = light_position[i] - P;
      float d = length(to_light);
      l = to_light / d;
      vec3 c = light_attenuation[i];
      f = min(1.0 / (c.x + c.y * d + c.z * d * d), 1.0);
      if (LIGHT_TYPE[i] == SPOT) {
        float cos_angle = dot(-l, light_direction[i]);
        f *= cos_angle >= light_cos_cutoff[i] ? power(max(cos_angle, 0.0), light_exponent[i]) : 0.0;
      }
    }
    float n_dot_l = dot(n, l);
    if (n_dot_l > 0.0) {  // spec = 0 where n.l <= 0, and the diffuse term is 0 there too
#if BLINN_PHONG
      float spec = power(max(dot(n, normalize(l + v)), 0.0), shininess);
#else
      float spec = power(max(dot(2.0 * n_dot_l * n - l, v), 0.0), shininess);
#endif
#if NUM_MAPS > 0
      f *= shadow_visibility(i, P, n, l);
#endif
      I += f * light_color[i] * (k_d * n_dot_l + k_s * spec);
    }
  }
#endif
  return I;
}
)";

const char* const kVertexShader = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
#if FLAT
layout(location = 2) in vec3 a_centroid;
#endif
uniform mat4 model;
uniform mat4 view_projection;
uniform mat3 normal_matrix;  // inverse transpose of model's upper 3x3
#if PHONG
out vec3 v_world;
out vec3 v_normal;
#else
INTERPOLATION out vec3 v_front;
#if DOUBLE_SIDED
INTERPOLATION out vec3 v_back;
#endif
#endif

void main() {
  vec4 world = model * vec4(a_position, 1.0);
  gl_Position = view_projection * world;
#if PHONG
  v_world = world.xyz;
  v_normal = normal_matrix * a_normal;
#else
#if FLAT
  vec3 P = (model * vec4(a_centroid, 1.0)).xyz;  // the same for the triangle's three vertices
#else
  vec3 P = world.xyz;
#endif
  vec3 n = normalize(normal_matrix * a_normal);
  v_front = illuminate(P, n);
#if DOUBLE_SIDED
  v_back = illuminate(P, -n);  // what the back face sees: the normal negated
#endif
#endif
}
)";

const char* const kFragmentShader = R"(
out vec4 frag_colour;
#if PHONG
in vec3 v_world;
in vec3 v_normal;
#else
INTERPOLATION in vec3 v_front;
#if DOUBLE_SIDED
INTERPOLATION in vec3 v_back;
#endif
#endif

void main() {
#if PHONG
  vec3 n = normalize(v_normal);
#if DOUBLE_SIDED
  if (!gl_FrontFacing) n = -n;
#endif
  frag_colour = vec4(illuminate(v_world, n), 1.0);
#elif DOUBLE_SIDED
  frag_colour = vec4(gl_FrontFacing ? v_front : v_back, 1.0);
#else
  frag_colour = vec4(v_front, 1.0);
#endif
}
)";

std::string light_types(const std::vector<Light>& lights) {
  std::string list;
  for (const Light& light : lights) {
    if (!list.empty()) list += ", ";
    list += light.type == LightType::directional ? "DIRECTIONAL" : light.type == LightType::point ? "POINT" : "SPOT";
  }
  return list;
}

std::string int_array(const std::vector<int>& values) {
  std::string list;
  for (int v : values) list += (list.empty() ? "" : ", ") + std::to_string(v);
  return list;
}

std::string preamble(const ProgramKey& key, const std::vector<Light>& lights, const ShadowLayout& shadows) {
  std::string s = "#version 330 core\n";
  s += "#define FLAT " + std::to_string(key.shading == ShadingMode::flat) + "\n";
  s += "#define PHONG " + std::to_string(key.shading == ShadingMode::phong) + "\n";
  s += "#define DOUBLE_SIDED " + std::to_string(key.double_sided) + "\n";
  s += "#define BLINN_PHONG " + std::to_string(key.model == ReflectionModel::blinn_phong) + "\n";
  // flat: every vertex of a triangle carries the same colour, so no interpolation.
  s += std::string("#define INTERPOLATION ") + (key.shading == ShadingMode::flat ? "flat" : "smooth") + "\n";
  s += "#define NUM_LIGHTS " + std::to_string(lights.size()) + "\n";
  s += "const int DIRECTIONAL = 0, POINT = 1, SPOT = 2;\n";
  if (!lights.empty())
    s += "const int LIGHT_TYPE[NUM_LIGHTS] = int[NUM_LIGHTS](" + light_types(lights) + ");\n";
  s += "#define NUM_MAPS " + std::to_string(shadows.layers) + "\n";
  if (shadows.layers > 0) {
    s += "const int LIGHT_MAP[NUM_LIGHTS] = int[NUM_LIGHTS](" + int_array(shadows.first) + ");\n";
    s += "const int LIGHT_MAPS[NUM_LIGHTS] = int[NUM_LIGHTS](" + int_array(shadows.count) + ");\n";
    s += "const float CONSTANT_BIAS = " + std::to_string(raster::kConstantBias) + ", SLOPE_BIAS = " +
         std::to_string(raster::kSlopeBias) + ", MAX_SLOPE = " + std::to_string(raster::kMaxSlope) + ";\n";
  }
  return s;
}

// The info log of a shader or program that failed, on one line:
// read(capacity, buffer) is glGetShaderInfoLog or glGetProgramInfoLog.
template <typename Read>
std::string one_line_log(Read&& read) {
  char log[2048] = {};
  read(static_cast<GLsizei>(sizeof log), log);
  std::string line(log);
  for (char& c : line)
    if (c == '\n') c = ' ';
  return line;
}

GLuint compile(GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  const std::string log = one_line_log([&](GLsizei n, char* b) { glGetShaderInfoLog(shader, n, nullptr, b); });
  glDeleteShader(shader);
  throw Error(std::string("GLSL: ") + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
              " shader does not compile: " + log);
}

}  // namespace

GLuint link_program(const std::string& vertex_source, const std::string& fragment_source) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint id = glCreateProgram();
  glAttachShader(id, vertex);
  glAttachShader(id, fragment);
  glLinkProgram(id);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = 0;
  glGetProgramiv(id, GL_LINK_STATUS, &ok);
  if (ok) return id;
  const std::string log = one_line_log([&](GLsizei n, char* b) { glGetProgramInfoLog(id, n, nullptr, b); });
  glDeleteProgram(id);
  throw Error("GLSL: program does not link: " + log);
}

Program::Program(const ProgramKey& key, const std::vector<Light>& lights, const ShadowLayout& shadows)
    : flat_(key.shading == ShadingMode::flat) {
  const std::string head = preamble(key, lights, shadows);
  const bool lit_per_fragment = key.shading == ShadingMode::phong;
  id_ = link_program(head + (lit_per_fragment ? "" : kIlluminate) + kVertexShader,
                     head + (lit_per_fragment ? kIlluminate : "") + kFragmentShader);
  view_projection_ = location("view_projection");
  model_ = location("model");
  normal_matrix_ = location("normal_matrix");
  eye_ = location("eye");
  ambient_ = location("ambient");
  k_a_ = location("k_a");
  k_d_ = location("k_d");
  k_s_ = location("k_s");
  shininess_ = location("shininess");
  emission_ = location("emission");
  light_color_ = location("light_color");
  light_position_ = location("light_position");
  light_direction_ = location("light_direction");
  light_attenuation_ = location("light_attenuation");
  light_exponent_ = location("light_exponent");
  light_cos_cutoff_ = location("light_cos_cutoff");
  shadow_maps_ = location("shadow_maps");
  map_view_projection_ = location("map_view_projection");
  map_texel_ = location("map_texel");
  map_size_ = location("map_size");
}

Program::~Program() { glDeleteProgram(id_); }

// -1 for a uniform the compiler removed; glUniform* then does nothing.
GLint Program::location(const char* name) const { return glGetUniformLocation(id_, name); }

void Program::set_scene(const Scene& scene, const glm::mat4& view_projection) const {
  glUniformMatrix4fv(view_projection_, 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform3fv(eye_, 1, glm::value_ptr(scene.camera.eye));
  glUniform3fv(ambient_, 1, glm::value_ptr(scene.ambient));
  const auto count = static_cast<GLsizei>(scene.lights.size());
  std::vector<glm::vec3> color, position, direction, attenuation;
  std::vector<float> exponent, cos_cutoff;
  for (const Light& light : scene.lights) {
    color.push_back(light.color);
    position.push_back(light.position);
    direction.push_back(light.direction);
    attenuation.push_back(light.attenuation);
    exponent.push_back(light.exponent);
    cos_cutoff.push_back(std::cos(glm::radians(light.cutoff_deg)));
  }
  if (count == 0) return;
  glUniform3fv(light_color_, count, glm::value_ptr(color[0]));
  glUniform3fv(light_position_, count, glm::value_ptr(position[0]));
  glUniform3fv(light_direction_, count, glm::value_ptr(direction[0]));
  glUniform3fv(light_attenuation_, count, glm::value_ptr(attenuation[0]));
  glUniform1fv(light_exponent_, count, exponent.data());
  glUniform1fv(light_cos_cutoff_, count, cos_cutoff.data());
}

void Program::set_object(const glm::mat4& model) const {
  glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
  // Flat shading's geometric normal is that of the triangle's winding in world
  // space, cross(M e1, M e2) = det(M) M^-T cross(e1, e2): a mirroring model
  // matrix turns it against the transformed object-space one.
  if (flat_ && glm::determinant(glm::mat3(model)) < 0) normal_matrix = -normal_matrix;
  glUniformMatrix4fv(model_, 1, GL_FALSE, glm::value_ptr(model));
  glUniformMatrix3fv(normal_matrix_, 1, GL_FALSE, glm::value_ptr(normal_matrix));
}

void Program::set_material(const Material& material) const {
  glUniform3fv(k_a_, 1, glm::value_ptr(material.ambient));
  glUniform3fv(k_d_, 1, glm::value_ptr(material.diffuse));
  glUniform3fv(k_s_, 1, glm::value_ptr(material.specular));
  glUniform1f(shininess_, material.shininess);
  glUniform3fv(emission_, 1, glm::value_ptr(material.emission));
}

void Program::set_shadow_maps(const std::vector<glm::mat4>& view_projection, const std::vector<glm::vec2>& texel,
                              int size, int unit) const {
  if (view_projection.empty()) return;
  const auto count = static_cast<GLsizei>(view_projection.size());
  glUniform1i(shadow_maps_, unit);
  glUniformMatrix4fv(map_view_projection_, count, GL_FALSE, glm::value_ptr(view_projection[0]));
  glUniform2fv(map_texel_, count, glm::value_ptr(texel[0]));
  glUniform1f(map_size_, float(size));
}

}  // namespace valgus::bench
