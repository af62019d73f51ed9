(() => {
  const n = FRAME_OF.length;
  const $ = (id) => document.getElementById(id);
  const canvas = $("frame"), list = $("steps"), items = list.children;
  const g = canvas && canvas.getContext("2d");
  // Each frame's parts as images, decoded once; a frame is its key frame's picture with the
  // parts of every frame after it painted over, in order.
  const parts = FRAMES.map(([, ...ps]) => ps.map(([x, y, src]) => { const im = new Image(); im.src = src; return [x, y, im]; }));
  const keyOf = (k) => { while (k > 0 && FRAMES[k][0] !== 1) k--; return k; };
  let painted = -1, wanted = -1, ready = false;
  function paint(k) {
    wanted = k;
    if (!g || !ready || k === painted) return;
    const key = keyOf(k);
    const from = painted >= key && painted < k ? painted + 1 : key;
    for (let j = from; j <= k; j++) for (const [x, y, im] of parts[j]) g.drawImage(im, x, y);
    painted = k;
    canvas.dataset.frame = String(k);
  }
  Promise.all(parts.flat().map(([, , im]) => im.decode())).then(() => { ready = true; if (wanted >= 0) paint(wanted); });
  const sentence = $("sentence"), counter = $("counter"), scrub = $("scrub");
  const play = $("play"), speed = $("speed");
  let current = -1, timer = null;

  // Shows the state after step i (clamped to the trace) and marks it in the list.
  function show(i, fromAddress) {
    if (items.length === 0) { counter.textContent = "no steps"; return; }
    i = Math.max(0, Math.min(items.length - 1, Math.floor(i) || 0));
    if (current >= 0) { items[current].classList.remove("current"); items[current].removeAttribute("aria-current"); }
    current = i;
    const li = items[i];
    li.classList.add("current");
    li.setAttribute("aria-current", "step");
    if (n > 0) paint(FRAME_OF[i]);
    sentence.textContent = "Step " + i + ": " + li.textContent;
    counter.textContent = "step " + i + " of 0–" + (items.length - 1);
    scrub.value = i;
    // Scroll the list panel (not the page) so the current step is in view.
    if (li.offsetTop < list.scrollTop || li.offsetTop + li.offsetHeight > list.scrollTop + list.clientHeight) {
      list.scrollTop = li.offsetTop - list.clientHeight / 3;
    }
    if (!fromAddress) history.replaceState(null, "", "#step=" + i);
  }

  function stop() { clearInterval(timer); timer = null; play.textContent = "▶ play"; play.setAttribute("aria-label", "play"); }
  function start() {
    if (current >= items.length - 1) show(0);
    timer = setInterval(() => { if (current >= items.length - 1) stop(); else show(current + 1); }, 1000 / Number(speed.value));
    play.textContent = "❚❚ pause";
    play.setAttribute("aria-label", "pause");
  }
  function toggle() { if (timer) stop(); else start(); }

  function fromHash() {
    const m = /^#step=(\d+)$/.exec(location.hash);
    return m ? Number(m[1]) : 0;
  }

  const click = (id, f) => $(id).addEventListener("click", (e) => { f(); e.currentTarget.blur(); });
  click("first", () => show(0));
  click("back", () => show(current - 1));
  click("play", toggle);
  click("forward", () => show(current + 1));
  click("last", () => show(items.length - 1));
  speed.addEventListener("change", () => { if (timer) { stop(); start(); } });
  scrub.addEventListener("input", () => show(Number(scrub.value)));
  list.addEventListener("click", (e) => { const li = e.target.closest("li"); if (li) show(Number(li.id.slice(1))); });
  window.addEventListener("hashchange", () => show(fromHash(), true));
  document.addEventListener("keydown", (e) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const onControl = e.target === scrub || e.target === speed;
    switch (e.key) {
      case "ArrowRight": if (onControl) return; show(current + 1); break;
      case "ArrowLeft": if (onControl) return; show(current - 1); break;
      case "Home": show(0); break;
      case "End": show(items.length - 1); break;
      case " ": toggle(); break;
      default: return;
    }
    e.preventDefault();
  });
  show(fromHash(), true);
})();
