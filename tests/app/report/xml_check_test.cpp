// The test helper that judges the report's SVG files must itself reject what is not XML.
#include "app/report/xml_check.hpp"

#include <gtest/gtest.h>

namespace fixdec {
namespace {

using test::check_xml;

TEST(XmlCheck, AcceptsWellFormedDocumentAndListsElements)
{
    const auto r = check_xml("<?xml version=\"1.0\"?>\n<svg a=\"1\"><!-- c --><g class=\"x data\"><circle r='2'/></g>"
                             "<text>a &amp; b &#60; &#x3c;</text></svg>\n");
    ASSERT_TRUE(r.ok()) << r.error;
    ASSERT_EQ(r.elements.size(), 4u);
    EXPECT_EQ(r.elements[0].name, "svg");
    EXPECT_TRUE(r.elements[1].has_class("data"));
    EXPECT_TRUE(r.elements[1].has_class("x"));
    EXPECT_FALSE(r.elements[1].has_class("dat"));
    EXPECT_EQ(r.elements[2].depth, 2);
    EXPECT_EQ(r.elements[2].attribute("r"), "2");
}

TEST(XmlCheck, RejectsMalformedDocuments)
{
    for (const char* bad : {"<svg><g></svg>", "<svg></g>", "<svg a=1/>", "<svg a=\"1\" a=\"2\"/>", "<svg>a & b</svg>",
                            "<svg>a &nbsp; b</svg>", "<svg a=\"x<y\"/>", "<svg/><svg/>", "text<svg/>", "<svg", "",
                            "<svg><!-- open</svg>", "<svg a=\"1\"b=\"2\"/>", "<svg>&#;</svg>"})
        EXPECT_FALSE(check_xml(bad).ok()) << bad;
}

}  // namespace
}  // namespace fixdec
