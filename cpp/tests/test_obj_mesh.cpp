// The .obj reader accepts the common forms and names file and line on bad input.
#include "neubot/obj_mesh.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace neubot;

TEST(ObjMesh, ReadsVerticesAndTriangulatesPolygons) {
    std::istringstream in(
        "# a square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\nf -1 -2 -3\n");
    const MeshSpec m = parse_obj(in, "square.obj");
    EXPECT_EQ(m.vertices.size(), 12u);
    ASSERT_EQ(m.triangles.size(), 9u);
    EXPECT_EQ(m.triangles[3], 0);
    EXPECT_EQ(m.triangles[4], 2);
    EXPECT_EQ(m.triangles[5], 3);
    EXPECT_EQ(m.triangles[6], 3);  // -1 is the last vertex
}

TEST(ObjMesh, BadIndexNamesFileAndLine) {
    std::istringstream in("v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 7\n");
    try {
        parse_obj(in, "bad.obj");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("bad.obj:4:"), std::string::npos) << e.what();
    }
}

TEST(ObjMesh, BadVertexAndEmptyFileAreErrors) {
    std::istringstream v("v 0 zero 0\n");
    EXPECT_THROW(parse_obj(v, "v.obj"), std::invalid_argument);
    std::istringstream empty("# nothing\n");
    EXPECT_THROW(parse_obj(empty, "empty.obj"), std::invalid_argument);
    EXPECT_THROW(read_obj("/nonexistent/shape.obj"), std::invalid_argument);
}
