morphox_add_layer(morphox_mesh
  SOURCES mesh_seeding.cpp rest_mesh.cpp size_field.cpp triangle_locator.cpp
  PRIVATE_LIBS CGAL::CGAL)
