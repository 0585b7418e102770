gpgstack_add_gtest(line_chart_test LABEL plots LIBS gpgstack_plots)
