// SPDX-License-Identifier: GPL-3.0-or-later
// SPDX-FileCopyrightText: 2026 The Trajecta authors

#include "report/reportlayout.h"

#include "render/figure.h"

#include <QFontMetricsF>
#include <QPagedPaintDevice>
#include <QPainter>

#include <algorithm>

namespace trajecta::ui {

namespace {

/// Rows a table keeps together at a page break, on either side of it.
constexpr int kMinRowsPerPage = 3;
/// A table up to this share of the body height is never split.
constexpr double kShortTable = 0.3;

} // namespace

ReportFigure ReportFigure::of(std::shared_ptr<render::Figure> figure)
{
    ReportFigure f;
    f.aspect = figure->preferredAspect();
    f.paint = [figure](QPainter& p, const QRectF& r) { figure->paint(&p, r); };
    f.parts = {figure};
    return f;
}

ReportLayout::ReportLayout(QPagedPaintDevice* device, QPainter* painter, QString footerLeft,
                           QString footerCentre, int totalPages)
    : m_device(device), m_p(painter), m_footerLeft(std::move(footerLeft)),
      m_footerCentre(std::move(footerCentre)), m_total(totalPages)
{
    m_dpi = device->logicalDpiY();
    m_page = QRectF(0, 0, device->width(), device->height());
    const double margin = mm(16.0);
    // The footer sits in the bottom 8 mm of the body's box.
    m_body = m_page.adjusted(margin, margin, -margin, -margin - mm(8.0));
    m_y = m_body.top();
}

QFont ReportLayout::font(double points, bool bold, bool italic)
{
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setStyleHint(QFont::SansSerif);
    f.setPointSizeF(points);
    f.setBold(bold);
    f.setItalic(italic);
    // Letter spacing turns the fi/fl/ff ligatures off.
    f.setLetterSpacing(QFont::AbsoluteSpacing, 0.05);
    return f;
}

void ReportLayout::finish()
{
    ensure(0.0);
    footer();
}

void ReportLayout::newPage()
{
    footer();
    if (drawing())
        m_device->newPage();
    ++m_pageNumber;
    m_y = m_body.top();
}

double ReportLayout::textHeight(const QString& text, const QFont& f, double width) const
{
    const QFontMetricsF fm(f, m_device);
    return fm.boundingRect(QRectF(0, 0, width, 1e9), Qt::TextWordWrap, text).height();
}

void ReportLayout::ensure(double height)
{
    double headings = 0.0;
    for (const Pending& h : m_pending)
        headings += h.before + h.height + h.after;
    if (m_y + headings + height > m_body.bottom() && m_y > m_body.top())
        newPage();
    const std::vector<Pending> pending = std::move(m_pending);
    m_pending.clear();
    for (const Pending& h : pending)
        drawPending(h);
}

void ReportLayout::drawPending(const Pending& h)
{
    // Space above a heading, but not at the top of a page.
    if (m_y > m_body.top())
        m_y += h.before;
    if (drawing()) {
        m_p->setFont(h.font);
        m_p->setPen(Qt::black);
        m_p->drawText(QRectF(m_body.left(), m_y, m_body.width(), h.height), Qt::TextWordWrap,
                      h.text);
        if (h.rule) {
            m_p->setPen(QPen(QColor(0x99, 0x99, 0x99), pt(0.5)));
            m_p->drawLine(QPointF(m_body.left(), m_y + h.height + pt(1)),
                          QPointF(m_body.right(), m_y + h.height + pt(1)));
        }
    }
    m_y += h.height + h.after;
}

void ReportLayout::pendHeading(const QString& text, const QFont& f, double before, double after,
                               bool rule)
{
    m_pending.push_back(
        {text, f, pt(before), textHeight(text, f, m_body.width()), pt(after), rule});
}

void ReportLayout::title(const QString& text)
{
    paragraph(text, font(17, true), 6);
}

void ReportLayout::heading(const QString& text)
{
    pendHeading(text, font(12.5, true), 8, 5, true);
}

void ReportLayout::subheading(const QString& text)
{
    pendHeading(text, font(10.5, true), 4, 2, false);
}

void ReportLayout::lead(const QString& text)
{
    pendHeading(text, font(9.5), 0, 4, false);
}

void ReportLayout::paragraph(const QString& text, const QFont& f, double afterPt,
                             const QColor& colour)
{
    const double h = textHeight(text, f, m_body.width());
    ensure(h);
    if (drawing()) {
        m_p->setFont(f);
        m_p->setPen(colour);
        m_p->drawText(QRectF(m_body.left(), m_y, m_body.width(), h), Qt::TextWordWrap, text);
    }
    m_y += h + pt(afterPt);
}

void ReportLayout::list(const QStringList& items, bool numbered, const QColor& colour)
{
    const QFont f = font(9.5);
    const double indent = pt(16);
    const double w = m_body.width() - indent;
    int n = 1;
    for (const QString& item : items) {
        const double h = textHeight(item, f, w);
        ensure(h);
        if (drawing()) {
            m_p->setFont(f);
            m_p->setPen(colour);
            const QString marker = numbered ? QString::number(n) + '.' : QStringLiteral("\u2022");
            m_p->drawText(QRectF(m_body.left(), m_y, indent - pt(3), h),
                          Qt::AlignRight | Qt::AlignTop, marker);
            m_p->drawText(QRectF(m_body.left() + indent, m_y, w, h), Qt::TextWordWrap, item);
        }
        m_y += h + pt(2);
        ++n;
    }
    space(3);
}

ReportLayout::Columns ReportLayout::columns(const ReportTable& t) const
{
    const std::size_t n = t.header.size();
    std::vector<double> w(n, 1.0);
    std::copy_n(t.weights.begin(), std::min(n, t.weights.size()), w.begin());
    double sum = 0.0;
    for (double x : w)
        sum += x;
    Columns c;
    double x = m_body.left();
    for (std::size_t i = 0; i < n; ++i) {
        c.lefts.push_back(x);
        c.widths.push_back(m_body.width() * w[i] / sum);
        x += c.widths.back();
    }
    return c;
}

double ReportLayout::rowHeight(const QStringList& cells, const QFont& f, const Columns& c) const
{
    const double pad = pt(2.5);
    double h = 0.0;
    for (std::size_t i = 0; i < c.widths.size() && i < std::size_t(cells.size()); ++i)
        h = std::max(h, textHeight(cells[int(i)], f, c.widths[i] - 2 * pad));
    return h + 2 * pad;
}

void ReportLayout::drawRow(const QStringList& cells, const QFont& f, const Columns& c,
                           double height, QColor fill)
{
    if (!drawing())
        return;
    const double pad = pt(2.5);
    if (fill.isValid())
        m_p->fillRect(QRectF(m_body.left(), m_y, m_body.width(), height), fill);
    m_p->setFont(f);
    m_p->setPen(Qt::black);
    for (std::size_t i = 0; i < c.widths.size() && i < std::size_t(cells.size()); ++i)
        m_p->drawText(QRectF(c.lefts[i] + pad, m_y + pad, c.widths[i] - 2 * pad, height - 2 * pad),
                      Qt::TextWordWrap, cells[int(i)]);
    m_p->setPen(QPen(QColor(0xbb, 0xbb, 0xbb), pt(0.4)));
    m_p->drawLine(QPointF(m_body.left(), m_y + height), QPointF(m_body.right(), m_y + height));
}

std::vector<bool> ReportLayout::tableBreaks(const std::vector<double>& heights,
                                            double headHeight) const
{
    // Rows fill the page; at the first row that does not fit the table breaks, unless that
    // would leave fewer than kMinRowsPerPage rows for the last page: then the break moves
    // up, as far as the current page keeps kMinRowsPerPage rows itself.
    const int n = static_cast<int>(heights.size());
    std::vector<bool> breakBefore(heights.size(), false);
    double y = m_y;
    int start = 0;
    for (int k = 0; k < n; ++k) {
        if (y + heights[k] > m_body.bottom() && k > start) {
            int at = k;
            if (n - k < kMinRowsPerPage)
                at = std::clamp(n - kMinRowsPerPage, std::min(k, start + kMinRowsPerPage), k);
            breakBefore[at] = true;
            y = m_body.top() + headHeight;
            for (int j = at; j < k; ++j)
                y += heights[j];
            start = at;
        }
        y += heights[k];
    }
    return breakBefore;
}

double ReportLayout::tableHeight(const ReportTable& t) const
{
    const Columns c = columns(t);
    double h = rowHeight(t.header, font(8.5, true), c);
    for (const QStringList& row : t.rows)
        h += rowHeight(row, font(8.5), c);
    return h + pt(8);
}

void ReportLayout::keepTogether(double height)
{
    if (height <= m_body.height())
        ensure(height);
}

void ReportLayout::table(const ReportTable& t)
{
    const QFont f = font(8.5);
    const QFont bold = font(8.5, true);
    const Columns c = columns(t);
    const QColor headFill(0xe4, 0xe8, 0xec), shade(0xf6, 0xf7, 0xf8);
    const double headH = rowHeight(t.header, bold, c);
    std::vector<double> heights;
    double total = headH;
    for (const QStringList& row : t.rows) {
        heights.push_back(rowHeight(row, f, c));
        total += heights.back();
    }
    // A short table stays on one page; a long one starts where its header and its first
    // rows fit (the lead-in and heading waiting for it go with them).
    double start = headH;
    for (std::size_t k = 0; k < heights.size() && k < std::size_t(kMinRowsPerPage); ++k)
        start += heights[k];
    ensure(total <= m_body.height() * kShortTable ? total : start);
    drawRow(t.header, bold, c, headH, headFill);
    m_y += headH;
    const std::vector<bool> breakBefore = tableBreaks(heights, headH);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        if (breakBefore[r]) {
            newPage();
            drawRow(t.header, bold, c, headH, headFill);
            m_y += headH;
        }
        drawRow(t.rows[r], f, c, heights[r], r % 2 == 1 ? shade : QColor());
        m_y += heights[r];
    }
    space(8);
}

void ReportLayout::figure(const ReportFigure& fig, const QString& caption, double widthFraction)
{
    const double w = m_body.width() * widthFraction;
    double h = w * fig.aspect;
    const double maxH = m_body.height() * 0.62;
    double drawW = w;
    if (h > maxH) {
        h = maxH;
        drawW = h / fig.aspect;
    }
    const QFont cf = font(8.5, false, true);
    const double ch = textHeight(caption, cf, m_body.width());
    ensure(h + ch + pt(6));
    const QRectF r(m_body.left() + (m_body.width() - drawW) / 2.0 + mm(m_figureOffset), m_y, drawW,
                   h);
    m_placed.push_back({m_pageNumber, r, caption, fig.parts});
    if (drawing()) {
        m_p->save();
        m_p->setClipRect(r);
        fig.paint(*m_p, r);
        m_p->restore();
        m_p->setPen(QPen(QColor(0xbb, 0xbb, 0xbb), pt(0.4)));
        m_p->setBrush(Qt::NoBrush);
        m_p->drawRect(r);
    }
    m_y += h + pt(3);
    paragraph(caption, cf, 8, QColor(0x33, 0x33, 0x33));
}

void ReportLayout::verbatim(const QString& text)
{
    QFont f(QStringLiteral("DejaVu Sans Mono"));
    f.setStyleHint(QFont::Monospace);
    f.setPointSizeF(7.0);
    const QFontMetricsF fm(f, m_device);
    const double gutter = pt(10);
    const double width = m_body.width() - gutter;
    const double advance = fm.horizontalAdvance(QLatin1Char('M'));
    const int columns = std::max(20, int(width / advance));
    const double lineH = fm.lineSpacing();
    QString expanded;
    expanded.reserve(text.size());
    int column = 0;
    for (const QChar ch : text) {
        if (ch == QLatin1Char('\t')) {
            const int n = 8 - column % 8;
            expanded += QString(n, QLatin1Char(' '));
            column += n;
        } else {
            expanded += ch;
            column = ch == QLatin1Char('\n') ? 0 : column + 1;
        }
    }
    // A final newline ends the last line; it starts no empty one.
    if (expanded.endsWith(QLatin1Char('\n')))
        expanded.chop(1);
    const QStringList lines = expanded.split(QLatin1Char('\n'));
    for (const QString& line : lines) {
        for (qsizetype at = 0; at == 0 || at < line.size(); at += columns) {
            ensure(lineH);
            if (drawing()) {
                m_p->setFont(f);
                if (at > 0) {
                    m_p->setPen(QColor(0x88, 0x88, 0x88));
                    m_p->drawText(QRectF(m_body.left(), m_y, gutter - pt(2), lineH),
                                  Qt::AlignRight | Qt::AlignTop, QStringLiteral("\u21aa"));
                }
                m_p->setPen(Qt::black);
                m_p->drawText(QPointF(m_body.left() + gutter, m_y + fm.ascent()),
                              line.mid(at, columns));
            }
            m_y += lineH;
        }
    }
    space(6);
}

void ReportLayout::footer()
{
    if (!drawing())
        return;
    m_p->setFont(font(7.5));
    const double top = m_page.bottom() - mm(16.0) - mm(4.0);
    const QRectF r(m_body.left(), top, m_body.width(), mm(6.0));
    m_p->setPen(QPen(QColor(0xaa, 0xaa, 0xaa), pt(0.4)));
    m_p->drawLine(r.topLeft(), r.topRight());
    m_p->setPen(QColor(0x55, 0x55, 0x55));
    m_p->drawText(r, Qt::AlignLeft | Qt::AlignBottom, m_footerLeft);
    m_p->drawText(r, Qt::AlignHCenter | Qt::AlignBottom, m_footerCentre);
    m_p->drawText(r, Qt::AlignRight | Qt::AlignBottom,
                  tr("Page %1 of %2").arg(m_pageNumber).arg(m_total));
}

} // namespace trajecta::ui
