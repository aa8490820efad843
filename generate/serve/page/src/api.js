// The studio's JSON API (docs/api.md), as small async functions. Every failure becomes an
// ApiError carrying the server's message ({"error": ...} or a refused step's "error").

export class ApiError extends Error {
  constructor(status, message, body) {
    super(message);
    this.status = status;
    this.body = body;
  }
}

async function call(method, url, body) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const response = await fetch(url, init);
  const text = await response.text();
  let json = null;
  try {
    json = text ? JSON.parse(text) : null;
  } catch {
    json = null;
  }
  if (!response.ok) {
    const message = (json && json.error) || `${response.status} ${response.statusText}`;
    throw new ApiError(response.status, message, json);
  }
  return json;
}

const scene = (id) => `/api/scenes/${encodeURIComponent(id)}`;

export const api = {
  generate: (text, samples, seed) => call('POST', '/api/scenes', { text, samples, seed }),
  scene: (id) => call('GET', scene(id)),
  session: (id) => call('GET', `${scene(id)}/session`),
  command: (id, command) => call('POST', `${scene(id)}/commands`, { command }),
  undo: (id) => call('POST', `${scene(id)}/undo`),
  redo: (id) => call('POST', `${scene(id)}/redo`),
  place: (id, object, position, yaw) => {
    const body = {};
    if (position) body.position = position;
    if (yaw !== undefined) body.yaw = yaw;
    return call('PUT', `${scene(id)}/objects/${encodeURIComponent(object)}`, body);
  },
  select: (id, ids) => call('PUT', `${scene(id)}/selection`, { ids }),
  stats: (category) => call('GET', `/api/stats/${encodeURIComponent(category)}`),
  glbUrl: (id, version) => `${scene(id)}.glb?v=${version}`,
  previewUrl: (id, version, w = 800, h = 600) => `${scene(id)}/preview.png?w=${w}&h=${h}&v=${version}`,
  sceneUrl: (id) => scene(id),
};
