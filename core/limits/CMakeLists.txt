# limits: what any file VisGuide reads may hold (InputLimits.h) and the bounded reading and
# nesting checks every reader runs first. The bottom of the dependency graph: no dependencies.
visguide_add_core_module(limits
  SOURCES TextInput.cpp YamlSubset.cpp
  DEPENDS)
