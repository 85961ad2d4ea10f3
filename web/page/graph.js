// sok space as a graph: modules grouped by subsystem (the name's first part), their
// connections, state by colour, restarts and node in the label.
import cytoscape from 'cytoscape';

export const subsystem = (name) => (name.includes('/') ? name.slice(0, name.indexOf('/')) : '');

const stateClass = (s) =>
  s === 'running' ? 'running' : s === 'suspended' ? 'suspended' : s === 'held' || s === 'down' ? 'held' : 'lost';

export function makeGraph(container, onSelect) {
  const cy = cytoscape({
    container,
    wheelSensitivity: 0.3,
    style: [
      { selector: 'node', style: { label: 'data(label)', 'font-size': 9, 'text-wrap': 'wrap', 'text-valign': 'center',
          width: 'label', height: 'label', padding: 5, shape: 'round-rectangle', 'background-color': '#66bb6a', 'border-width': 1, 'border-color': '#555' } },
      { selector: 'node.suspended', style: { 'background-color': '#fdd835' } },
      { selector: 'node.held', style: { 'background-color': '#ffa726' } },
      { selector: 'node.lost', style: { 'background-color': '#e53935' } },
      { selector: 'node.sub', style: { 'background-color': '#eceff1', 'background-opacity': 0.6, 'text-valign': 'top', 'font-size': 11, 'font-weight': 'bold', 'border-color': '#b0bec5' } },
      { selector: 'node:selected', style: { 'border-width': 3, 'border-color': '#1565c0' } },
      { selector: 'edge', style: { width: 1.2, 'curve-style': 'bezier', 'target-arrow-shape': 'triangle', 'arrow-scale': 0.7, 'line-color': '#90a4ae', 'target-arrow-color': '#90a4ae' } },
    ],
  });
  cy.on('tap', 'node', (e) => { if (!e.target.hasClass('sub')) onSelect(e.target.id()); });
  let shape = '';
  return {
    cy,
    update(modules) {
      const els = [], subs = new Set();
      const names = new Set(modules.map((m) => m.name));
      const nodes = new Set(modules.map((m) => m.node));  // name the node only on a rack
      for (const m of modules) {
        const sub = subsystem(m.name);
        if (sub) subs.add(sub);
        const label = m.name.slice(sub ? sub.length + 1 : 0) + (m.restarts ? ` ↻${m.restarts}` : '') + (nodes.size > 1 && m.node ? `\n@${m.node}` : '');
        els.push({ group: 'nodes', data: { id: m.name, label, parent: sub ? 'sub:' + sub : undefined }, classes: stateClass(m.state) });
      }
      for (const s of subs) els.push({ group: 'nodes', data: { id: 'sub:' + s, label: s }, classes: 'sub' });
      const edges = new Map();
      for (const m of modules)
        for (const c of m.connections) {
          const src = c.src.slice(0, c.src.lastIndexOf(':')), dst = c.dst.slice(0, c.dst.lastIndexOf(':'));
          if (names.has(src) && names.has(dst)) edges.set(c.src + '>' + c.dst, { src, dst });
        }
      for (const [id, e] of edges) els.push({ group: 'edges', data: { id, source: e.src, target: e.dst } });
      // A gesture's module from the page (page/…) comes and goes in a second: it is added or
      // removed in place, without laying the graph out anew (a layout costs the page's
      // thread hundreds of ms on a busy machine, and the person's next tap would wait).
      const transient = (id) => id === 'sub:page' || id.includes('page/');
      const now = els.map((e) => e.data.id).filter((id) => !transient(id)).sort().join('|');
      const have = new Set(cy.elements().map((e) => e.id()));
      if (now === shape) {
        const want = new Set(els.map((e) => e.data.id));
        cy.elements().filter((e) => transient(e.id()) && !want.has(e.id())).remove();
        const added = els.filter((x) => transient(x.data.id) && !have.has(x.data.id));
        const order = (x) => (x.group === 'edges' ? 2 : x.data.id.startsWith('sub:') ? 0 : 1);  // parents, nodes, then edges
        for (const e of added.sort((a, b) => order(a) - order(b))) cy.add(e);
      }
      if (now !== shape) {  // modules or connections came or went: lay out anew
        shape = now;
        const selected = cy.$(':selected').map((n) => n.id());
        cy.elements().remove();
        cy.add(els);
        for (const id of selected) cy.getElementById(id).select();
        // Laid out afresh (cose from the last places spreads the graph wider at each change).
        cy.layout({ name: 'cose', animate: false, nodeDimensionsIncludeLabels: true, randomize: true }).run();
      } else {
        for (const e of els) if (e.group === 'nodes') {
          const n = cy.getElementById(e.data.id);
          n.data('label', e.data.label);
          if (!n.hasClass('sub')) n.classes(e.classes);
        }
      }
    },
  };
}
