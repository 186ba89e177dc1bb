# Scene snapshot → Coin scene graph, shared by the GUI and the offscreen renderer. The snapshot
# header is plain data over geometry and math, so this needs no scene layer. Coin is PUBLIC: the
# API hands out SoSeparator roots the caller renders and unrefs.
graspsim_add_layer(render_coin
  SOURCES coin_scene.cc coin_shapes.cc camera.cc hull_scene.cc text_overlay.cc
  PUBLIC_DEPS graspsim::geometry Coin::Coin)
