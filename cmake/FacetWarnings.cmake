# Facet's warning flags. add_compile_options is directory-scoped: they reach every target defined in Facet's
# own folders and none of a project that links Facet or adds it as a subdirectory.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # Descriptions are meant to be filled with designated initializers, leaving the rest at their defaults.
  -Wno-missing-field-initializers)
if(FACET_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
