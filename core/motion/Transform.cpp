#include "core/motion/Transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace twh {

glm::mat4 Transform::matrix() const {
  glm::mat4 m = glm::mat4_cast(glm::quat(rotation));
  m[3] = glm::vec4(glm::vec3(translation), 1.0f);
  return m;
}

} // namespace twh
