# The renderer: geometry, cameras and layouts without a display; pixels under Xvfb.
twh_add_test(test_render_geometry
  SOURCES test_character_mesh.cpp test_camera.cpp test_layout.cpp test_headless_display.cpp
          test_dyad_placement.cpp test_contact_shadow.cpp
  LIBS twh_render twh_takes)
twh_add_test(test_render XVFB SOURCES test_render.cpp LIBS twh_render twh_takes)
# Character models imported with Assimp (tests/data/character), bound to BVH skeletons.
twh_add_test(test_imported_character XVFB SOURCES test_imported_character.cpp
  LIBS twh_render twh_takes)
# The generated body of hand-made skeletons of other naming families (tests/data/bvh/families).
twh_add_test(test_render_families XVFB SOURCES test_render_families.cpp LIBS twh_render)
