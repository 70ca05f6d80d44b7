# The rolling model shown in docs/adding-a-policy.md is the one tests/policy/rolling_spring.cpp
# compiles and verifies: the document must contain the header verbatim.
file(READ ${HEADER} header)
file(READ ${DOC} doc)
string(FIND "${doc}" "${header}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${DOC} does not contain ${HEADER} verbatim; copy the header into it")
endif()
