gpgstack_add_gtest(name_table_test LABEL names LIBS gpgstack_names)
