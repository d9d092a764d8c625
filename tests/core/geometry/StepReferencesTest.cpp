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
  EXPECT_EQ(checkStepReferences(file("#1=A('a' 'b');\n")), "entity #1: two parameters without a ',' between them");
  EXPECT_EQ(checkStepReferences(file("#1=A((1,2)(3));\n")), "entity #1: two parameters without a ',' between them");
  EXPECT_EQ(checkStepReferences(file("#1=A();\n#2=B(#1 .T.);\n")), "entity #2: two parameters without a ',' between them");
  EXPECT_EQ(checkStepReferences(file("#1=( A(2) B() C('x',#2, (1.,-2.E-3)) );\n#2=D(.T.,$,*, 'it''s' /* c */ ,(3));\n")), "")
      << "a complex instance and every kind of parameter, commas between them";
}

}  // namespace step_references_test
}  // namespace weldcell::geometry::detail
