# The output layer (core/output): the one atomic writer, the protection of inputs, batch output names.
foreach(name atomic_write input_protection naming)
  rigscope_add_test(NAME test_output_${name} SOURCES test_output_${name}.cpp)
endforeach()
