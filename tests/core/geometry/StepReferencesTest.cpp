// The STEP entity reference check that runs before OpenCASCADE (geometry's detail).
#include "geometry/detail/StepReferences.hpp"

#include <gtest/gtest.h>

namespace weldcell::geometry::detail {
namespace step_references_test {

std::string file(const std::string& data) {
  return "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('a #1 in a string'),'2;1');\nENDSEC;\nDATA;\n" + data +
         "ENDSEC;\nEND-ISO-10303-21;\n";
}

TEST(StepReferencesTest, AWellFormedGraphPasses) {
  EXPECT_EQ(checkStepReferences(file("#1=CARTESIAN_POINT('#9;',(0.,0.,0.));\n/* #77 */#2 = VERTEX_POINT('',#1);\n"
                                     "#3=EDGE_CURVE('',#2,#2,#4,.T.);\n#4=LINE('it''s #5',#1,#1);\n")),
            "");
}

TEST(StepReferencesTest, DuplicatesDanglingReferencesAndCyclesAreNamed) {
  EXPECT_EQ(checkStepReferences(file("#1=A();\n#1=B();\n")), "entity #1 is defined twice");
  EXPECT_EQ(checkStepReferences(file("#1=A(#2);\n")), "entity #1 references #2, which is not defined");
  EXPECT_EQ(checkStepReferences(file("#1=A(#1);\n")), "entity #1 references itself: a reference cycle");
  EXPECT_EQ(checkStepReferences(file("#1=A(#2);\n#2=B(#3);\n#3=C(#1);\n")),
            "entity #1 references itself (through #3): a reference cycle");
}

TEST(StepReferencesTest, BrokenStructureIsASyntaxError) {
  EXPECT_EQ(checkStepReferences(file("#1=A('abc);\n")), "entity #1: a string that does not end");
  EXPECT_EQ(checkStepReferences(file("#1=A((1);\n")), "entity #1: a ';' inside parentheses");
  EXPECT_EQ(checkStepReferences(file("#1=A(1))\n;")), "entity #1: a ')' without its '('");
  EXPECT_EQ(checkStepReferences(file("#1 A(1);\n")), "entity #1 without '='");
  EXPECT_EQ(checkStepReferences(file("#99999999999999999999999=A();\n")), "a '#' without an entity number");
  EXPECT_EQ(checkStepReferences(file("#1=A('\xC3\xA9');\n")), "") << "UTF-8 in strings (edition 3)";
  EXPECT_EQ(checkStepReferences(file("#1=\xC3\xA9();\n")), "entity #1: a byte that is not text outside a string (195)");
  EXPECT_EQ(checkStepReferences(file("GARBAGE;\n")), "the DATA section holds something that is no entity instance");
  EXPECT_EQ(checkStepReferences(file("#1=A('it''s');\n") + "more"), "text after END-ISO-10303-21;");
  EXPECT_EQ(checkStepReferences("ISO-10303-21;\nHEADER;\nENDSEC;\nEND-ISO-10303-21;\n"), "no DATA section");
  EXPECT_EQ(checkStepReferences("ISO-10303-21;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n"), "no HEADER; after ISO-10303-21;");
  EXPECT_EQ(checkStepReferences("ISO-10303-21;\nHEADER;\nF('a);\nENDSEC;\n"), "header entity F: a string that does not end");
  // found by fuzz_step (2026-12-24, OCCT 7.6 crashed in Interface_InterfaceModel::AddEntity):
  // parameters need a ',' between them; a complex instance's records do not
  EXPECT_EQ(checkStepReferences("ISO-10303-21;HEADER;N(()''',(),,('(''));ENDSEC;DATA;#1=N();ENDSEC;END-ISO-10303-21;"),
            "header entity N: two parameters without a ',' between them");
  EXPECT_EQ(checkStepReferences(file("#1=A((1,2)(3));\n")), "entity #1: two parameters without a ',' between them");
  EXPECT_EQ(checkStepReferences(file("#1=A();\n#2=B(#1 .T.);\n")), "entity #2: two parameters without a ',' between them");
  EXPECT_EQ(checkStepReferences(file("#1=( A(2) B() C('x',#2, (1.,-2.E-3)) );\n#2=D(.T.,$,*, /* c */ 'it''s' ,(3));\n")), "")
      << "a complex instance and every kind of parameter, commas between them";
}

// A bypass of the checks above (found reviewing fuzz_step's open hang): OCCT 7.6's lexer ends a
// string only at an apostrophe followed by spaces or line breaks and a ',' or ')', also the second
// of a doubled ''. Where the string of ISO 10303-21 ended elsewhere OCCT read other entities
// (defined twice, references to none) and SetEntityNumbers read uninitialised memory.
TEST(StepReferencesTest, StringsEndWhereOpenCascadeEndsThem) {
  const std::string readsOn = ": a string not followed by ',' or ')' (OpenCASCADE would read on past its end)";
  const std::string endsEarly = ": a string with '' before a ',' or ')' (OpenCASCADE would end the string there)";
  EXPECT_EQ(checkStepReferences(file("#1=A('a' 'b');\n")), "entity #1" + readsOn);
  EXPECT_EQ(checkStepReferences(file("#1=A('a'/* c */,1);\n")), "entity #1" + readsOn) << "a comment";
  EXPECT_EQ(checkStepReferences(file("#1=A('a'\t,1);\n")), "entity #1" + readsOn) << "a tab";
  EXPECT_EQ(checkStepReferences(file("#1=A('p'',());\n#1=A(#9);\n#2=A(');\n#2=A(1,'x');\n")), "entity #1" + endsEarly)
      << "OCCT read #1 twice, #1=A('p'',()) and #1=A(#9), and a reference to #9";
  EXPECT_EQ(checkStepReferences(file("#1=A('it'' \r\n) or not');\n")), "entity #1" + endsEarly);
  // the header is read by the same lexer
  EXPECT_EQ(checkStepReferences("ISO-10303-21;\nHEADER;\nF('a'b');\nENDSEC;\n"), "header entity F" + readsOn);
  EXPECT_EQ(checkStepReferences("ISO-10303-21;\nHEADER;\nF('a'',');\nENDSEC;\n"), "header entity F" + endsEarly);
  EXPECT_EQ(checkStepReferences(file("#1=A('it''s','',(''),'''','a''''b',' ''x'' ' ,\r\n'c'\n);\n")), "")
      << "'' inside strings, empty strings, blanks and line breaks before the ',' or ')'";
}

// OCCT 7.6 reads entity numbers into an int: #2147483648 crashed it, #4294967298 was #2 there.
TEST(StepReferencesTest, EntityNumbersFitOpenCascadesInt) {
  const std::string tooLarge = ": number too large (OpenCASCADE reads entity numbers as 32-bit integers)";
  EXPECT_EQ(checkStepReferences(file("#2147483647=A();\n#1=B(#2147483647);\n")), "");
  EXPECT_EQ(checkStepReferences(file("#2147483648=A();\n")), "entity #2147483648" + tooLarge);
  EXPECT_EQ(checkStepReferences(file("#1=A(#2);\n#2=A(0);\n#4294967298=A();\n")), "entity #4294967298" + tooLarge);
  EXPECT_EQ(checkStepReferences(file("#1=A(#4294967297,());\n")), "entity #1 references #4294967297" + tooLarge);
}

}  // namespace step_references_test
}  // namespace weldcell::geometry::detail
