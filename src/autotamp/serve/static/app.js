// autotamp serve: the page. Plain JavaScript, no build step. Every text that came from a user, a
// scenario file or a model is put in the page with textContent (or as an SVG attribute value),
// never parsed as HTML.
"use strict";

const SVG_NS = "http://www.w3.org/2000/svg";
const MARGIN = 14;
const $ = (id) => document.getElementById(id);

const page = {
  config: null,
  scenario: null, // the scenario detail shown
  job: null, // id of the job on screen
  stream: null, // its EventSource
  submittedAt: 0,
  plan: null, // {agents: [{name, colour, extent, waypoints}], end}
  states: {},
  playing: false,
  lastFrame: 0,
};

// -- small helpers ---------------------------------------------------------------------------------

function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, String(value));
  for (const child of children) node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  return node;
}

function svg(tag, attributes = {}, text) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, String(value));
  if (text !== undefined) node.textContent = String(text);
  return node;
}

function clear(node) {
  while (node.firstChild) node.removeChild(node.firstChild);
}

function show(node, visible) {
  node.hidden = !visible;
}

function seconds(value) {
  return `${Number(value).toFixed(2)} s`;
}

async function api(path, options = {}) {
  const response = await fetch(path, {
    ...options,
    headers: { "Content-Type": "application/json", Accept: "application/json", ...(options.headers || {}) },
  });
  let body = null;
  try {
    body = await response.json();
  } catch (error) {
    body = null;
  }
  if (!response.ok) {
    const detail = body && typeof body.detail === "string" ? body.detail : `HTTP ${response.status}`;
    const retry = response.headers.get("Retry-After");
    throw new Error(retry ? `${detail} (retry in ${retry} s)` : detail);
  }
  return body;
}

function showError(id, message) {
  const node = $(id);
  node.textContent = message || "";
  show(node, Boolean(message));
}

// -- the map ---------------------------------------------------------------------------------------

function projection(scene) {
  const [x0, x1, y0, y1] = scene.bounds;
  const s = scene.scale;
  return {
    x: (x) => MARGIN + (x - x0) * s,
    y: (y) => MARGIN + (y1 - y) * s,
    length: (d) => d * s,
    width: (x1 - x0) * s + 2 * MARGIN,
    height: (y1 - y0) * s + 2 * MARGIN,
  };
}

function points(list, p) {
  return list.map(([x, y]) => `${p.x(x).toFixed(2)},${p.y(y).toFixed(2)}`).join(" ");
}

function pentagon(cx, cy, r) {
  const corners = [];
  for (let k = 0; k < 5; k += 1) {
    const angle = -Math.PI / 2 + (2 * Math.PI * k) / 5;
    corners.push(`${(cx + r * Math.cos(angle)).toFixed(2)},${(cy + r * Math.sin(angle)).toFixed(2)}`);
  }
  return corners.join(" ");
}

function drawScene(scene) {
  const map = $("map");
  clear(map);
  const p = projection(scene);
  map.setAttribute("viewBox", `0 0 ${p.width.toFixed(1)} ${p.height.toFixed(1)}`);
  const [x0, x1, y0, y1] = scene.bounds;
  map.append(svg("rect", { class: "workspace", x: p.x(x0), y: p.y(y1), width: p.length(x1 - x0), height: p.length(y1 - y0) }));
  const regions = svg("g", { id: "regions" });
  const labels = svg("g", { id: "labels" });
  for (const region of scene.regions) {
    const shape = svg("polygon", {
      class: region.obstacle ? "region obstacle" : "region",
      points: points(region.points, p),
      fill: region.fill,
      stroke: region.stroke,
      "data-region": region.name,
    });
    const heights = region.heights ? `, z ${region.heights[0]}–${region.heights[1]}` : "";
    shape.append(svg("title", {}, `${region.name}: ${region.colour} ${region.function}${heights}`));
    regions.append(shape);
    if (region.label) {
      const x = p.x(region.label.x);
      const y = p.y(region.label.y);
      const text = svg("text", {
        class: region.label.halo ? "label halo" : "label",
        x, y, fill: region.label.colour, "font-size": region.label.size,
        transform: region.label.rotation ? `rotate(${-region.label.rotation} ${x} ${y})` : "",
      }, region.name);
      labels.append(text);
      if (region.heights) {
        labels.append(svg("text", {
          class: "label halo height", x, y: y + region.label.size, fill: region.label.colour,
          "font-size": Math.max(8, region.label.size * 0.8),
        }, `z ${region.heights[0]}–${region.heights[1]}`));
      }
    }
  }
  map.append(regions, labels);
  const starts = svg("g", { id: "starts" });
  for (const agent of scene.agents) {
    const [sx, sy] = agent.start;
    const [ex, ey] = agent.extent;
    starts.append(svg("rect", {
      class: "start-box", x: p.x(sx - ex), y: p.y(sy + ey), width: p.length(2 * ex), height: p.length(2 * ey),
      stroke: agent.colour, "data-agent": agent.name,
    }));
    starts.append(svg("circle", { class: "start", cx: p.x(sx), cy: p.y(sy), r: 4, fill: agent.colour }));
    if (agent.goal) {
      starts.append(svg("polygon", { class: "goal", points: pentagon(p.x(agent.goal[0]), p.y(agent.goal[1]), 7), fill: agent.colour }));
    }
    if (scene.agents.length > 1) {
      starts.append(svg("text", { class: "agent-name halo", x: p.x(sx) + 6, y: p.y(sy) - 6, fill: agent.colour }, agent.name));
    }
  }
  map.append(starts, svg("g", { id: "paths" }), svg("g", { id: "trails" }), svg("g", { id: "robots" }));
}

// -- the plan and its animation --------------------------------------------------------------------

function positionAt(waypoints, t) {
  if (t <= waypoints[0][0]) return waypoints[0].slice(1);
  for (let k = 1; k < waypoints.length; k += 1) {
    const [tb, ...b] = waypoints[k];
    if (t <= tb) {
      const [ta, ...a] = waypoints[k - 1];
      const f = tb > ta ? (t - ta) / (tb - ta) : 1;
      return a.map((value, i) => value + f * (b[i] - value));
    }
  }
  return waypoints[waypoints.length - 1].slice(1);
}

function setPlan(planJson, states) {
  const scene = page.scenario.scene;
  const byName = new Map(scene.agents.map((agent) => [agent.name.toLowerCase(), agent]));
  const agents = planJson.agents.map((entry) => {
    const agent = byName.get(entry.name.toLowerCase());
    return { name: entry.name, colour: agent.colour, extent: agent.extent, waypoints: entry.waypoints };
  });
  const end = Math.max(0, ...agents.map((agent) => agent.waypoints[agent.waypoints.length - 1][0]));
  page.plan = { agents, end };
  page.states = states || {};
  const p = projection(scene);
  const paths = $("paths");
  clear(paths);
  clear($("robots"));
  clear($("trails"));
  for (const agent of agents) {
    const line = svg("polyline", {
      class: "plan-path", points: points(agent.waypoints.map((w) => [w[1], w[2]]), p), stroke: agent.colour,
      "data-agent": agent.name, "data-waypoints": agent.waypoints.length,
    });
    paths.append(line);
    for (const w of agent.waypoints) {
      const dot = svg("circle", { class: "waypoint", cx: p.x(w[1]), cy: p.y(w[2]), r: 2.5, fill: agent.colour });
      dot.append(svg("title", {}, `${agent.name} at t = ${seconds(w[0])}`));
      paths.append(dot);
    }
    $("trails").append(svg("polyline", { class: "trail", stroke: agent.colour, "data-agent": agent.name }));
    const robot = svg("g", { class: "robot", "data-agent": agent.name });
    const [ex, ey] = agent.extent;
    robot.append(
      svg("rect", { class: "robot-box", width: p.length(2 * ex), height: p.length(2 * ey), stroke: agent.colour }),
      svg("circle", { class: "robot-dot", r: 5, fill: agent.colour }),
    );
    if (scene.dim === 3 || agents.length > 1) robot.append(svg("text", { class: "robot-label halo", fill: agent.colour }));
    $("robots").append(robot);
  }
  drawStates();
  const slider = $("time");
  slider.max = end.toFixed(3);
  slider.step = Math.max(end / 1000, 0.001).toFixed(4);
  slider.disabled = false;
  $("play").disabled = false;
  renderAt(0);
}

function renderAt(t) {
  if (!page.plan) return;
  const scene = page.scenario.scene;
  const p = projection(scene);
  $("time").value = String(t);
  $("clock").textContent = `t = ${seconds(t)}`;
  $("map").dataset.time = t.toFixed(3);
  for (const agent of page.plan.agents) {
    const here = positionAt(agent.waypoints, t);
    const past = agent.waypoints.filter((w) => w[0] < t).map((w) => [w[1], w[2]]);
    past.push([here[0], here[1]]);
    const trail = $("trails").querySelector(`[data-agent="${CSS.escape(agent.name)}"]`);
    trail.setAttribute("points", points(past, p));
    const robot = $("robots").querySelector(`[data-agent="${CSS.escape(agent.name)}"]`);
    const [ex, ey] = agent.extent;
    const box = robot.querySelector("rect");
    box.setAttribute("x", p.x(here[0] - ex));
    box.setAttribute("y", p.y(here[1] + ey));
    const dot = robot.querySelector("circle");
    dot.setAttribute("cx", p.x(here[0]));
    dot.setAttribute("cy", p.y(here[1]));
    robot.dataset.x = here[0].toFixed(4);
    robot.dataset.y = here[1].toFixed(4);
    const label = robot.querySelector("text");
    if (label) {
      label.setAttribute("x", p.x(here[0]) + 8);
      label.setAttribute("y", p.y(here[1]) - 8);
      label.textContent = scene.dim === 3 ? `${agent.name} z ${here[2].toFixed(2)}` : agent.name;
    }
  }
  for (const row of document.querySelectorAll("#states li[data-start]")) {
    const start = Number(row.dataset.start);
    const next = row.nextElementSibling ? Number(row.nextElementSibling.dataset.start) : Infinity;
    row.classList.toggle("current", start <= t && t < next);
  }
}

function drawStates() {
  const box = $("states");
  clear(box);
  const colours = new Map(page.scenario.scene.regions.map((region) => [region.name, region.stroke]));
  for (const agent of page.plan.agents) {
    const list = el("ol", { class: "state-sequence", "data-agent": agent.name });
    for (const state of page.states[agent.name] || []) {
      const item = el("li", { "data-start": state.start });
      item.append(el("span", { class: "when" }, seconds(state.start)));
      if (state.regions.length === 0) item.append(el("span", { class: "region none" }, "no region"));
      for (const name of state.regions) {
        const chip = el("span", { class: "region" }, name);
        chip.style.borderColor = colours.get(name) || "#999";
        item.append(chip);
      }
      list.append(item);
    }
    const heading = el("h3", {}, `${agent.name}: state sequence`);
    heading.style.color = agent.colour;
    box.append(el("section", { class: "states-of" }, heading, list));
  }
}

function frame(now) {
  if (!page.playing) return;
  const speed = Number($("speed").value) || 1;
  const dt = page.lastFrame ? (now - page.lastFrame) / 1000 : 0;
  page.lastFrame = now;
  let t = Number($("time").value) + dt * speed;
  if (t >= page.plan.end) {
    t = page.plan.end;
    setPlaying(false);
  }
  renderAt(t);
  if (page.playing) requestAnimationFrame(frame);
}

function setPlaying(playing) {
  page.playing = playing && Boolean(page.plan);
  $("play").textContent = page.playing ? "Pause" : "Play";
  page.lastFrame = 0;
  if (page.playing) {
    if (Number($("time").value) >= page.plan.end) renderAt(0);
    requestAnimationFrame(frame);
  }
}

// -- scenarios -------------------------------------------------------------------------------------

function showScenario(detail) {
  page.scenario = detail;
  page.plan = null;
  setPlaying(false);
  $("play").disabled = true;
  $("time").disabled = true;
  $("clock").textContent = "t = 0.00 s";
  clear($("states"));
  const agents = detail.agents === 1 ? "1 robot" : `${detail.agents} robots`;
  $("scenario-description").textContent = `${detail.dim}D, ${agents}, horizon ${detail.horizon} s. ${detail.description}`;
  drawScene(detail.scene);
  const examples = $("examples");
  clear(examples);
  if (detail.examples.length) examples.append(el("span", { class: "muted" }, "Examples: "));
  for (const example of detail.examples) {
    const button = el("button", { type: "button", class: "example", title: `${example.source}: ${example.stl}` }, example.instruction);
    button.addEventListener("click", () => {
      $("instruction").value = example.instruction;
      $("instruction").focus();
    });
    examples.append(button);
  }
  if (detail.examples.length) $("instruction").placeholder = detail.examples[0].instruction;
}

async function loadScenario(key) {
  showError("upload-error", "");
  try {
    showScenario(await api(`/api/scenarios/${encodeURIComponent(key)}`));
  } catch (error) {
    showError("upload-error", error.message);
  }
}

async function uploadScenario(file) {
  showError("upload-error", "");
  try {
    const text = await file.text();
    const detail = await api("/api/scenarios", { method: "POST", body: JSON.stringify({ filename: file.name, text }) });
    const option = el("option", { value: detail.name }, `uploaded: ${detail.source}`);
    $("scenario").append(option);
    $("scenario").value = detail.name;
    showScenario(detail);
  } catch (error) {
    showError("upload-error", error.message);
  } finally {
    $("upload").value = "";
  }
}

// -- jobs ------------------------------------------------------------------------------------------

const MARKS = { true: "✓", false: "✗" };

function addStep(step) {
  const list = $("progress");
  const item = el("li", { class: step.ok ? "step ok" : "step failed", "data-stage": step.stage });
  item.append(el("span", { class: "mark" }, MARKS[step.ok]), el("span", { class: "stage" }, step.stage));
  const previous = [...list.querySelectorAll("li")].reverse().find((li) => li.dataset.stl);
  if (step.stl && (!previous || previous.dataset.stl !== step.stl)) item.append(el("code", {}, step.stl));
  item.dataset.stl = step.stl || (previous ? previous.dataset.stl : "");
  item.append(el("span", { class: "detail" }, `${step.detail} (${seconds(step.seconds)})`));
  if (step.understood_as) item.append(el("div", { class: "understood" }, `understood as: ${step.understood_as}`));
  list.append(item);
}

function setStatus(text) {
  $("job-status").textContent = text;
  document.body.dataset.jobStatus = text.split(" ")[0];
}

function showResult(view) {
  const result = view.result;
  show($("result-section"), true);
  if (!result) {
    $("outcome").textContent = `${view.status}: ${view.error || ""}`;
    $("outcome").className = "bad";
    $("stl").textContent = "";
    $("understood").textContent = "";
    $("planner").textContent = "";
    show($("downloads"), false);
    return;
  }
  $("outcome").textContent = `${result.outcome}: ${result.message}`;
  $("outcome").className = result.succeeded ? "good" : "bad";
  $("stl").textContent = result.stl || "(none)";
  const skipped = result.skipped.length ? ` (skipped: ${result.skipped.join(", ")})` : "";
  $("understood").textContent = (result.understood_as || "(no formula)") + skipped;
  const plan = result.plan;
  if (plan) {
    const robustness = plan.robustness === null ? "n/a" : plan.robustness.toFixed(3);
    const finish = plan.agents.map((a) => `${a.name} ${seconds(a.waypoints[a.waypoints.length - 1][0])}`).join(", ");
    $("planner").textContent = `${plan.status}, ${seconds(plan.solver.time_s)} on ${plan.solver.name}, ` +
      `robustness ${robustness}, verified ${plan.verified ? "yes" : "NO"}${finish ? `, finish ${finish}` : ""}`;
  } else {
    $("planner").textContent = "not planned";
  }
  if (result.usage) $("planner").textContent += `; model: ${result.usage}`;
  show($("downloads"), true);
  const plannable = Boolean(plan && plan.agents.length);
  $("download-plan").hidden = !plan;
  $("download-plan").href = `/api/jobs/${encodeURIComponent(view.id)}/plan.json`;
  $("download-transcript").href = `/api/jobs/${encodeURIComponent(view.id)}/transcript.json`;
  if (plannable) {
    setPlan(plan, result.states);
    $("map").dataset.planDrawnMs = (performance.now() - page.submittedAt).toFixed(1);
  }
}

function finish(view) {
  if (page.stream) page.stream.close();
  page.stream = null;
  $("submit").disabled = false;
  $("cancel").disabled = true;
  const took = view.seconds === null ? "" : ` in ${seconds(view.seconds)}`;
  setStatus(`${view.status}${took}`);
  if (view.error) showError("job-error", view.error);
  showResult(view);
}

function follow(id) {
  const stream = new EventSource(`/api/jobs/${encodeURIComponent(id)}/events`);
  page.stream = stream;
  stream.addEventListener("status", (event) => {
    const data = JSON.parse(event.data);
    setStatus(data.status === "queued" ? "queued: waiting for a free worker" : "running");
  });
  stream.addEventListener("step", (event) => addStep(JSON.parse(event.data)));
  stream.addEventListener("end", (event) => finish(JSON.parse(event.data)));
  stream.onerror = async () => {
    if (page.stream !== stream) return;
    stream.close();
    try {
      const view = await api(`/api/jobs/${encodeURIComponent(id)}`);
      if (["done", "failed", "cancelled"].includes(view.status)) finish(view);
      else setTimeout(() => page.job === id && follow(id), 500);
    } catch (error) {
      showError("job-error", `lost the job: ${error.message}`);
      $("submit").disabled = false;
      $("cancel").disabled = true;
    }
  };
}

async function submit(event) {
  event.preventDefault();
  const instruction = $("instruction").value.trim() || $("instruction").placeholder;
  if (!instruction || !page.scenario) return;
  $("instruction").value = instruction;
  showError("job-error", "");
  clear($("progress"));
  show($("progress-section"), true);
  show($("result-section"), false);
  if (page.stream) page.stream.close();
  page.plan = null;
  setPlaying(false);
  drawScene(page.scenario.scene);
  clear($("states"));
  $("submit").disabled = true;
  page.submittedAt = performance.now();
  delete $("map").dataset.planDrawnMs;
  try {
    const translator = document.querySelector("input[name=translator]:checked").value;
    const view = await api("/api/jobs", {
      method: "POST", body: JSON.stringify({ instruction, scenario: page.scenario.name, translator }),
    });
    page.job = view.id;
    $("cancel").disabled = false;
    setStatus(view.status);
    follow(view.id);
  } catch (error) {
    showError("job-error", error.message);
    setStatus("");
    $("submit").disabled = false;
  }
}

async function cancel() {
  if (!page.job) return;
  try {
    await api(`/api/jobs/${encodeURIComponent(page.job)}/cancel`, { method: "POST" });
  } catch (error) {
    showError("job-error", error.message);
  }
}

// -- start -----------------------------------------------------------------------------------------

async function start() {
  try {
    const [config, scenarios] = await Promise.all([api("/api/config"), api("/api/scenarios")]);
    page.config = config;
    $("instruction").maxLength = page.config.limits.instruction_chars;
    if (page.config.model) {
      $("model-name").textContent = `model: ${page.config.model}`;
      document.querySelector("input[value=llm]").disabled = false;
    }
    $("server-status").textContent = `autotamp ${page.config.version}`;
    for (const entry of scenarios) {
      $("scenario").append(el("option", { value: entry.name }, `${entry.name} (${entry.dim}D, ${entry.agents} robot${entry.agents > 1 ? "s" : ""})`));
    }
    const wanted = new URLSearchParams(location.search).get("scenario");
    const first = scenarios.some((s) => s.name === wanted) ? wanted : (scenarios.some((s) => s.name === "houseworld") ? "houseworld" : scenarios[0].name);
    $("scenario").value = first;
    await loadScenario(first);
    document.body.dataset.readyMs = performance.now().toFixed(1);
    document.body.dataset.ready = "1";
  } catch (error) {
    showError("job-error", `the server did not answer: ${error.message}`);
  }
}

document.addEventListener("DOMContentLoaded", () => {
  $("scenario").addEventListener("change", (event) => loadScenario(event.target.value));
  $("upload").addEventListener("change", (event) => event.target.files[0] && uploadScenario(event.target.files[0]));
  $("task-form").addEventListener("submit", submit);
  $("instruction").addEventListener("keydown", (event) => {
    if (event.key === "Enter" && (event.ctrlKey || event.metaKey)) $("task-form").requestSubmit();
  });
  $("cancel").addEventListener("click", cancel);
  $("play").addEventListener("click", () => setPlaying(!page.playing));
  $("time").addEventListener("input", (event) => {
    setPlaying(false);
    const value = Number(event.target.value);
    const step = Number(event.target.step) || 0;
    renderAt(page.plan && value > page.plan.end - step ? page.plan.end : value); // the end, past step rounding
  });
  start();
});
