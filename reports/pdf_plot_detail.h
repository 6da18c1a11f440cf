#pragma once
/// What the two halves of the plotting layer share (pdf_plot.cpp: the document and its
/// text; pdf_axes.cpp: axes, legends and number formats): PLplot pen, font and text escapes.
#include "reports/pdf_plot.h"

#include <string>

namespace forkbench::plot::detail {

/// The PLplot cmap0 index of a colour.
int index(Colour c);
/// PLplot treats '#' as the escape of its text commands; "##" is a literal '#'.
std::string escape(const std::string& s);
void selectFont(Font font);
void selectPen(const Pen& pen);

}  // namespace forkbench::plot::detail
