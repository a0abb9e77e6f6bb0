# Warning flags shared by every Facet target.
add_library(facet_warnings INTERFACE)
target_compile_options(facet_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # Descriptions are meant to be filled with designated initializers, leaving the rest at their defaults.
  -Wno-missing-field-initializers)
if(FACET_WARNINGS_AS_ERRORS)
  target_compile_options(facet_warnings INTERFACE -Werror)
endif()
