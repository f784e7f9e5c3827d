// Draws every chart of the page from its JSON block (report/line_chart.h) with
// uPlot. Sets body data-charts to the number drawn.
(function () {
  "use strict";
  const blocks = document.querySelectorAll("script.tc-chart");
  let drawn = 0;
  for (const block of blocks) {
    const spec = JSON.parse(block.textContent);
    const host = document.getElementById(block.dataset.for);
    if (!host) continue;
    // One x axis for all series: uPlot.join aligns them, gaps as null.
    const tables = spec.series.map((s) => [s.x, s.y]);
    const data = tables.length === 1 ? [tables[0][0], tables[0][1]] : uPlot.join(tables);
    const series = [{ label: spec.x_label }];
    for (const s of spec.series) {
      const one = { label: s.label, stroke: s.colour, width: 1.5, spanGaps: false };
      if (s.dashed) one.dash = [6, 4];
      if (s.points_only) {
        one.paths = () => null;
        one.points = { show: true, size: 5, fill: s.colour, stroke: s.colour };
      } else {
        one.points = { show: false };
      }
      series.push(one);
    }
    const yRange = (u, lo, hi) => [
      spec.y_min === null ? lo : spec.y_min,
      spec.y_max === null ? hi : spec.y_max,
    ];
    const width = Math.max(320, Math.min(900, host.parentElement.clientWidth || 900));
    const chart = new uPlot(
      {
        width,
        height: 300,
        scales: { x: { time: false }, y: { range: yRange } },
        axes: [{ label: spec.x_label }, { label: spec.y_label }],
        series,
      },
      data,
      host,
    );
    host.chart = chart;
    ++drawn;
  }
  document.body.dataset.charts = String(drawn);
})();
