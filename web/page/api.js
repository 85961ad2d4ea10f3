// The node's JSON API (web/api.hpp): reads are GETs, every change is a POST of the words
// of `cog sok` with the access token when the page has one.
let token = sessionStorage.getItem('cog-token') || '';

export function setToken(t) {
  token = t;
  sessionStorage.setItem('cog-token', t);
}

export async function get(path) {
  const r = await fetch(path, { cache: 'no-store', headers: token ? { Authorization: 'Bearer ' + token } : {} });
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || r.statusText);
  return body;
}

// `cog sok ARGS...` on the page's node: resolves to the reply, rejects with the node's
// (or the server's) one-line refusal.
export async function sok(...args) {
  const headers = { 'Content-Type': 'application/json' };
  if (token) headers.Authorization = 'Bearer ' + token;
  const r = await fetch('/api/sok', { method: 'POST', headers, body: JSON.stringify({ args }) });
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || r.statusText);
  return body;
}
