// sra studio: the little the pages need beyond htmx — the active tab, group checkboxes of the
// candidate tree, sorting and filtering of tables. No build step, no dependencies.
"use strict";

function studioActiveTab() {
  const section = document.querySelector("#main > section[data-tab]");
  if (!section) return;
  document.querySelectorAll("nav .tab").forEach(function (b) {
    b.classList.toggle("active", b.dataset.tab === section.dataset.tab);
  });
}

function studioGroupState(root) {
  // a group box is ticked when every leaf below it is, half-ticked when some are
  root.querySelectorAll("details").forEach(function (d) {
    const box = d.querySelector(":scope > summary > input.group");
    if (!box) return;
    const leaves = d.querySelectorAll("input[name=cand]");
    const on = Array.from(leaves).filter(function (x) { return x.checked; }).length;
    box.checked = leaves.length > 0 && on === leaves.length;
    box.indeterminate = on > 0 && on < leaves.length;
  });
}

function studioSort(th) {
  const table = th.closest("table");
  const body = table.tBodies[0];
  const col = Array.from(th.parentNode.children).indexOf(th);
  const up = th.dataset.sort !== "up";
  table.querySelectorAll("th").forEach(function (h) { delete h.dataset.sort; });
  th.dataset.sort = up ? "up" : "down";
  const rows = Array.from(body.rows);
  rows.sort(function (a, b) {
    const x = a.cells[col].textContent.trim(), y = b.cells[col].textContent.trim();
    const nx = parseFloat(x), ny = parseFloat(y);
    const c = (!isNaN(nx) && !isNaN(ny)) ? nx - ny : x.localeCompare(y);
    return up ? c : -c;
  });
  rows.forEach(function (r) { body.appendChild(r); });
}

function studioFilter(input) {
  const table = document.getElementById(input.dataset.table);
  if (!table) return;
  const words = input.value.toLowerCase().split(/\s+/).filter(Boolean);
  Array.from(table.tBodies[0].rows).forEach(function (r) {
    const text = r.textContent.toLowerCase();
    r.hidden = !words.every(function (w) { return text.includes(w); });
  });
}

document.addEventListener("change", function (e) {
  const t = e.target;
  if (t.matches("input.group")) {
    t.closest("details").querySelectorAll("input[name=cand]").forEach(function (x) { x.checked = t.checked; });
  }
  if (t.matches("input.group, input[name=cand]")) studioGroupState(document.getElementById("tree"));
});
document.addEventListener("click", function (e) {
  const th = e.target.closest("table.sortable th");
  if (th) studioSort(th);
});
document.addEventListener("input", function (e) {
  if (e.target.matches("input[data-table]")) studioFilter(e.target);
});
document.addEventListener("htmx:afterSettle", function () {
  studioActiveTab();
  const tree = document.getElementById("tree");
  if (tree) studioGroupState(tree);
});
document.addEventListener("DOMContentLoaded", function () {
  studioActiveTab();
  const tree = document.getElementById("tree");
  if (tree) studioGroupState(tree);
});
