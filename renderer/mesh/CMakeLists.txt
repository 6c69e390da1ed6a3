morphox_add_layer(morphox_mesh
  SOURCES interpolation_error.cpp mesh_seeding.cpp refinement_criterion.cpp rest_mesh.cpp size_field.cpp
          spatial_order.cpp split_choice.cpp triangle_locator.cpp
  PRIVATE_LIBS CGAL::CGAL)
