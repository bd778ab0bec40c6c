#include "kernel/core/transform_stack.h"

#include "kernel/core/error.h"

namespace gestalt {

void TransformStack::Pop() {
  if (stack_.size() <= 1) throw InvalidInput("TransformStack::Pop: more pops than pushes");
  stack_.pop_back();
}

}  // namespace gestalt
