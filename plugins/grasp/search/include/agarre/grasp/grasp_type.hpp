// The two kinds of two-finger grasp (thesis §5.2.5, §5.2.7 step 2, figure 5.6).
#pragma once

#include <string_view>

namespace agarre::grasp {

enum class GraspType {
  squeezing,  // the fingers close on the object: the space between the contacts is object
  expansion,  // the fingers open inside a hole or a concavity: the space between is empty
};

std::string_view to_string(GraspType type);

}  // namespace agarre::grasp
