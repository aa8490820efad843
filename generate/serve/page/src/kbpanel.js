// The KB panel: a category's priors from GET /api/stats/CATEGORY, as small tables with bars
// (support parents, support surfaces, counts per scene type) and a scatter of the relative-
// position samples about its most frequent reference (top-down, the reference at the centre,
// its front towards the bottom).

const el = (tag, props = {}, ...children) => {
  const e = Object.assign(document.createElement(tag), props);
  for (const c of children) e.append(c);
  return e;
};
const pct = (p) => `${(100 * p).toFixed(0)}%`;

function backoffNote(b) {
  if (!b) return '';
  return b.level === 0 ? `${b.observations} observations` : `backed off ${b.level} to ${b.used} (${b.observations})`;
}

function answerTable(title, answer, limit = 6) {
  const table = el('table');
  table.append(el('tr', {}, el('th', { colSpan: 3, textContent: `${title} — ${backoffNote(answer.backoff)}` })));
  if (!answer.items.length) table.append(el('tr', {}, el('td', { className: 'note', textContent: 'none observed' })));
  for (const item of answer.items.slice(0, limit)) {
    const bar = el('div', { className: 'bar' });
    bar.style.width = pct(item.probability);
    table.append(el('tr', {}, el('td', { textContent: item.name }), el('td', { textContent: pct(item.probability) }), el('td', { style: 'width:40%' }, bar)));
  }
  return table;
}

function countsTable(counts) {
  const table = el('table');
  table.append(el('tr', {}, el('th', { colSpan: 2, textContent: 'count per scene (when present)' })));
  const types = Object.keys(counts);
  if (!types.length) table.append(el('tr', {}, el('td', { className: 'note', textContent: 'none observed' })));
  for (const t of types.slice(0, 6)) {
    const c = counts[t];
    const hist = Object.entries(c.histogram).map(([n, k]) => `${n}: ${k}`).join(', ');
    table.append(el('tr', {}, el('td', { textContent: t }), el('td', { textContent: `mean ${c.mean.toFixed(1)} (${hist})` })));
  }
  return table;
}

function scatter(position) {
  const canvas = el('canvas', { width: 300, height: 220 });
  const g = canvas.getContext('2d');
  const s = position.samples;
  const extent = Math.max(0.5, ...s.map((p) => Math.max(Math.abs(p[0]), Math.abs(p[1])))) * 1.1;
  const scale = Math.min(canvas.width, canvas.height) / 2 / extent;
  const cx = canvas.width / 2, cy = canvas.height / 2;
  g.strokeStyle = '#ddd6cc';
  g.beginPath(); g.moveTo(0, cy); g.lineTo(canvas.width, cy); g.moveTo(cx, 0); g.lineTo(cx, canvas.height); g.stroke();
  g.fillStyle = '#2a2723';
  g.fillRect(cx - 4, cy - 4, 8, 8);
  g.fillStyle = 'rgba(192, 96, 43, 0.55)';
  for (const [x, y] of s) {
    g.beginPath();
    g.arc(cx + x * scale, cy - y * scale, 2.5, 0, Math.PI * 2);
    g.fill();
  }
  g.fillStyle = '#7a7268';
  g.font = '11px system-ui';
  g.fillText(`${extent.toFixed(1)} m`, canvas.width - 36, cy - 4);
  return canvas;
}

export function renderStats(container, stats) {
  container.replaceChildren();
  container.append(el('p', { className: 'note', textContent: stats.lineage.join(' > ') }));
  container.append(answerTable('support', stats.support_parents));
  container.append(answerTable('surface', stats.support_surfaces, 4));
  container.append(countsTable(stats.counts_per_scene));
  if (stats.size) {
    container.append(el('p', { className: 'note', textContent: `size ${stats.size.width_m.toFixed(2)} x ${stats.size.depth_m.toFixed(2)} x ${stats.size.height_m.toFixed(2)} m (${stats.size.n} from ${stats.size.source})` }));
  }
  const position = stats.positions[0];
  if (position) {
    const via = position.obj_backoff.level > 0 ? `; ${backoffNote(position.obj_backoff)}` : '';
    container.append(el('p', { className: 'note', textContent: `position about ${position.reference} (${position.relation.replace('_', '-')}, ${position.count} samples${via}); the reference at the centre, its front down` }));
    container.append(scatter(position));
  } else {
    container.append(el('p', { className: 'note', textContent: 'no relative-position samples' }));
  }
}
