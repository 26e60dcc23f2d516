// The behaviour of a ctrlbench web page: tables sorted by a click on a header, the filter by
// controller and group, and the interactive charts (uPlot) drawn from the data each chart's
// <figure> carries. Without this script the page still reads: the tables are plain HTML and
// every chart has its static SVG.
(function () {
  "use strict";

  // ---- Sortable tables ------------------------------------------------------------------
  // A numeric cell carries its full-precision value in data-value; a cell without one ("-",
  // "unsettled", "diverged") sorts after every number, whichever the direction.
  function cellKey(cell) {
    if (!cell) return { number: null, text: "" };
    const v = cell.getAttribute("data-value");
    const number = v === null || v === "" ? null : Number(v);
    return { number: Number.isFinite(number) ? number : null, text: cell.textContent.trim() };
  }

  function compareKeys(a, b, numeric) {
    if (numeric) {
      if (a.number === null && b.number === null) return a.text.localeCompare(b.text);
      if (a.number === null) return 1;
      if (b.number === null) return -1;
      return a.number - b.number;
    }
    return a.text.localeCompare(b.text, undefined, { numeric: true });
  }

  function sortTable(table, column, header) {
    const body = table.tBodies[0];
    if (!body) return;
    const ascending = header.getAttribute("aria-sort") !== "ascending";
    const numeric = header.classList.contains("num");
    const rows = Array.from(body.rows).map(function (row, index) {
      return { row: row, key: cellKey(row.cells[column]), index: index };
    });
    rows.sort(function (a, b) {
      let order = compareKeys(a.key, b.key, numeric);
      // Missing numbers stay last in both directions; only real values are reversed.
      const missing = numeric && (a.key.number === null || b.key.number === null);
      if (!ascending && !missing) order = -order;
      return order !== 0 ? order : a.index - b.index;
    });
    rows.forEach(function (r) { body.appendChild(r.row); });
    Array.from(header.parentNode.cells).forEach(function (th) { th.removeAttribute("aria-sort"); });
    header.setAttribute("aria-sort", ascending ? "ascending" : "descending");
  }

  function makeSortable(table) {
    const head = table.tHead;
    if (!head || head.rows.length !== 1) return;
    Array.from(head.rows[0].cells).forEach(function (th, column) {
      th.classList.add("sortable");
      th.tabIndex = 0;
      th.title = "sort by this column";
      const sort = function () { sortTable(table, column, th); };
      th.addEventListener("click", sort);
      th.addEventListener("keydown", function (e) {
        if (e.key === "Enter" || e.key === " ") { e.preventDefault(); sort(); }
      });
    });
  }

  // ---- Charts ---------------------------------------------------------------------------
  const charts = [];

  function formatValue(v) {
    if (v === null || v === undefined || !Number.isFinite(v)) return "-";
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(3) : Number(v.toPrecision(4)).toString();
  }

  // The settling bands (horizontal) and the declared bounds (vertical), dashed, with labels.
  function guidePlugin(spec, state) {
    return {
      hooks: {
        draw: [function (u) {
          const ctx = u.ctx;
          const box = u.bbox;
          ctx.save();
          ctx.beginPath();
          ctx.rect(box.left, box.top, box.width, box.height);
          ctx.clip();
          ctx.lineWidth = Math.max(1, devicePixelRatio);
          ctx.setLineDash([6 * devicePixelRatio, 4 * devicePixelRatio]);
          ctx.font = (11 * devicePixelRatio) + "px sans-serif";
          const labelled = [];  // the heights of the labels drawn, so that none overlaps another
          (spec.guides || []).forEach(function (g) {
            ctx.strokeStyle = g.color || "#555";
            ctx.fillStyle = g.color || "#555";
            const values = g.axis === "y" && g.symmetric && !state.log ? [g.value, -g.value] : [g.value];
            values.forEach(function (value) {
              if (g.axis === "y" && state.log && value <= 0) return;
              ctx.beginPath();
              if (g.axis === "x") {
                const x = u.valToPos(value, "x", true);
                ctx.moveTo(x, box.top);
                ctx.lineTo(x, box.top + box.height);
                ctx.stroke();
                ctx.fillText(g.label, x + 4 * devicePixelRatio, box.top + 12 * devicePixelRatio);
              } else {
                const y = u.valToPos(value, "y", true);
                ctx.moveTo(box.left, y);
                ctx.lineTo(box.left + box.width, y);
                ctx.stroke();
                const free = labelled.every(function (other) { return Math.abs(other - y) > 14 * devicePixelRatio; });
                if (value > 0 && free) {
                  ctx.fillText(g.label, box.left + box.width - ctx.measureText(g.label).width - 4, y - 3);
                  labelled.push(y);
                }
              }
            });
          });
          ctx.restore();
        }],
      },
    };
  }

  // Mouse wheel: zoom the time axis about the cursor. Shift + drag: pan it. (A plain drag
  // zooms to the box, a double click resets: uPlot's own.)
  function zoomPanPlugin(spec) {
    // On a log axis the zoom and the pan work on log10 x.
    const toAxis = spec.log_x ? Math.log10 : function (v) { return v; };
    const fromAxis = spec.log_x ? function (v) { return Math.pow(10, v); } : function (v) { return v; };
    return {
      hooks: {
        ready: [function (u) {
          const over = u.over;
          over.addEventListener("wheel", function (e) {
            e.preventDefault();
            const min = toAxis(u.scales.x.min), max = toAxis(u.scales.x.max);
            const at = toAxis(u.posToVal(e.offsetX, "x"));
            const factor = e.deltaY < 0 ? 0.75 : 1 / 0.75;
            u.setScale("x", { min: fromAxis(at - (at - min) * factor), max: fromAxis(at + (max - at) * factor) });
          }, { passive: false });
          u.root.addEventListener("mousedown", function (e) {
            if (!e.shiftKey || e.button !== 0) return;
            e.stopPropagation();
            e.preventDefault();
            const start = e.clientX;
            const x0 = toAxis(u.scales.x.min), x1 = toAxis(u.scales.x.max);
            const perPixel = (x1 - x0) / over.clientWidth;
            const move = function (m) {
              const shift = (m.clientX - start) * perPixel;
              u.setScale("x", { min: fromAxis(x0 - shift), max: fromAxis(x1 - shift) });
            };
            const up = function () {
              document.removeEventListener("mousemove", move);
              document.removeEventListener("mouseup", up);
            };
            document.addEventListener("mousemove", move);
            document.addEventListener("mouseup", up);
          }, true);
        }],
      },
    };
  }

  // The y range of a linear axis: the data, every guide (a declared bound above the data
  // still shows) and 0 for a duration, padded 5 %.
  function yRange(spec) {
    return function (u, min, max) {
      let low = spec.y_zero ? Math.min(0, min) : min, high = max;
      (spec.guides || []).forEach(function (g) {
        if (g.axis !== "y") return;
        high = Math.max(high, g.value);
        low = Math.min(low, g.symmetric ? -g.value : g.value);
      });
      if (!(high > low)) { low -= 1; high += 1; }
      const pad = 0.05 * (high - low);
      return [spec.y_zero && low >= 0 ? 0 : low - pad, high + pad];
    };
  }

  // Markers keep clear of the frame: 4 % of the span each side (of log10 x on a log axis).
  function xRange(spec) {
    return function (u, min, max) {
      if (spec.log_x) {
        const pad = Math.pow(max / min, 0.04) || 10;
        return [min / pad, max * pad];
      }
      const pad = 0.04 * (max - min) || 1;
      return [min - pad, max + pad];
    };
  }

  function seriesData(spec, log) {
    return spec.series.map(function (s) {
      if (!log) return s.values;
      return s.values.map(function (v) { return v === null || v === 0 ? null : Math.abs(v); });
    });
  }

  function chartWidth(holder) { return Math.max(280, holder.clientWidth || 600); }

  function buildChart(chart) {
    const spec = chart.spec;
    if (chart.plot) chart.plot.destroy();
    const state = chart.state;
    const series = [{ label: spec.x_label, value: function (u, v) { return formatValue(v); } }];
    spec.series.forEach(function (s, i) {
      const entry = {
        label: s.label,
        stroke: s.color,
        width: 1.5,
        spanGaps: false,
        show: state.shown[i],
        value: function (u, v) { return formatValue(v); },
      };
      if (s.dash && s.dash.length) entry.dash = s.dash;
      if (spec.step) entry.paths = uPlot.paths.stepped({ align: 1 });
      if (spec.markers) {
        entry.paths = function () { return null; };
        entry.points = { show: true, size: 6, width: 1, stroke: s.color, fill: s.color };
      }
      series.push(entry);
    });
    const options = {
      title: spec.title,
      width: chartWidth(chart.holder),
      height: 280,
      scales: {
        x: Object.assign({ time: false }, spec.log_x ? { distr: 3 } : {},
                         spec.markers ? { range: xRange(spec) } : {}),
        y: state.log ? { distr: 3 } : { range: yRange(spec) },
      },
      axes: [
        { label: spec.x_label },
        { label: state.log ? "|" + spec.y_label + "|" : spec.y_label, size: 60,
          values: function (u, ticks) { return ticks.map(formatValue); } },
      ],
      series: series,
      cursor: { drag: { x: true, y: false } },
      legend: { live: true },
      plugins: [guidePlugin(spec, state), zoomPanPlugin(spec)],
      hooks: {
        setSeries: [function (u, index, options) {
          if (index !== null && options && "show" in options) state.shown[index - 1] = options.show;
        }],
      },
    };
    chart.plot = new uPlot(options, [spec.x].concat(seriesData(spec, state.log)), chart.holder);
    chart.figure.setAttribute("data-scale", state.log ? "log" : "linear");
    const canvas = chart.holder.querySelector("canvas");
    if (canvas) {
      canvas.setAttribute("role", "img");
      canvas.setAttribute("aria-label", chart.figure.getAttribute("data-alt") || spec.title);
    }
  }

  function setUpChart(figure) {
    const data = figure.querySelector("script.chart-data");
    if (!data) return;
    const spec = JSON.parse(data.textContent);
    const tools = document.createElement("div");
    tools.className = "chart-tools";
    const holder = document.createElement("div");
    holder.className = "chart-canvas";
    figure.insertBefore(holder, figure.firstChild);
    figure.insertBefore(tools, holder);
    const chart = {
      figure: figure, holder: holder, spec: spec, plot: null,
      state: { log: false, shown: spec.series.map(function () { return true; }) },
    };
    const reset = document.createElement("button");
    reset.type = "button";
    reset.textContent = "reset zoom";
    reset.title = "drag: zoom to a span; wheel: zoom; shift + drag: pan; double click: reset";
    reset.addEventListener("click", function () {
      chart.plot.setScale("x", { min: spec.x[0], max: spec.x[spec.x.length - 1] });
    });
    tools.appendChild(reset);
    if (spec.log) {
      const log = document.createElement("button");
      log.type = "button";
      log.setAttribute("aria-pressed", "false");
      log.textContent = "log |" + spec.y_label + "|";
      log.addEventListener("click", function () {
        chart.state.log = !chart.state.log;
        log.setAttribute("aria-pressed", String(chart.state.log));
        buildChart(chart);
      });
      tools.appendChild(log);
    }
    buildChart(chart);
    charts.push(chart);
  }

  // ---- Filter by controller and group ---------------------------------------------------
  function applyFilter() {
    const controller = document.getElementById("filter-controller");
    const group = document.getElementById("filter-group");
    const c = controller ? controller.value : "";
    const g = group ? group.value : "";
    document.querySelectorAll("[data-controller], [data-group]").forEach(function (el) {
      const okController = !c || !el.hasAttribute("data-controller") || el.getAttribute("data-controller") === c;
      const okGroup = !g || !el.hasAttribute("data-group") || el.getAttribute("data-group") === g;
      el.hidden = !(okController && okGroup);
    });
    charts.forEach(function (chart) {
      chart.spec.series.forEach(function (s, i) {
        if (s.controller === undefined) return;
        const show = !c || s.controller === c;
        if (chart.plot.series[i + 1].show !== show) chart.plot.setSeries(i + 1, { show: show });
      });
    });
  }

  function setUpFilters() {
    ["filter-controller", "filter-group"].forEach(function (id) {
      const select = document.getElementById(id);
      if (!select) return;
      select.addEventListener("change", applyFilter);
      const box = select.closest(".filters");
      if (box) box.hidden = false;
    });
  }

  function start() {
    document.querySelectorAll("main table").forEach(makeSortable);
    document.querySelectorAll("figure.chart").forEach(setUpChart);
    setUpFilters();
    let pending = null;
    window.addEventListener("resize", function () {
      clearTimeout(pending);
      pending = setTimeout(function () {
        charts.forEach(function (chart) {
          chart.plot.setSize({ width: chartWidth(chart.holder), height: 280 });
        });
      }, 100);
    });
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})();
