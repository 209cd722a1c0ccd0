# strider_lgp: the Linear Genetic Programming core (no dependencies).
add_library(strider_lgp
  c_export.cpp
  effective.cpp
  listing.cpp
  random.cpp
  register_layout.cpp
  text_format.cpp
  validate.cpp
  variation.cpp
  vrm.cpp
)
target_include_directories(strider_lgp PUBLIC ${PROJECT_SOURCE_DIR}/src)
