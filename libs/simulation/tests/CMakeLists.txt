foreach(name closed_loop_test svg_figures_test)
  gpgstack_add_gtest(${name} LABEL simulation LIBS gpgstack_simulation TIMEOUT 300)
endforeach()
