add_library(vaup_figures STATIC
  canvas.cpp
  text.cpp
  panel.cpp
  legend.cpp
  episode_panel.cpp
  frame_grid.cpp
  counts_figure.cpp
  performance_figure.cpp
  comparison_figure.cpp
  levels_figure.cpp
  last_frames_figure.cpp
  heat_map.cpp)
target_link_libraries(vaup_figures PUBLIC vaup_gridworld PkgConfig::CAIRO PkgConfig::PANGOCAIRO
                                          fmt::fmt)
