// Run in each page by tests/offline_check.py (DevTools Runtime.evaluate): the page's
// math, images, fonts and widths, as one JSON object.
async () => {
  const out = {};
  const timeout = (ms) => new Promise((r) => setTimeout(r, ms));
  // MathJax: the page's configuration object is replaced by MathJax itself once it loads.
  const M = window.MathJax;
  out.mathjax = !!(M && M.startup && M.startup.promise);
  if (out.mathjax) await Promise.race([M.startup.promise, timeout(30000)]);
  // Images: wait for each to settle, then read its natural width.
  const images = [...document.images];
  images.forEach((img) => { img.loading = "eager"; });
  await Promise.race([
    Promise.all(images.map((img) => img.complete ? null : new Promise((r) => {
      img.addEventListener("load", r); img.addEventListener("error", r);
    }))),
    timeout(30000),
  ]);
  out.images = images.filter((img) => img.naturalWidth === 0)
    .map((img) => img.getAttribute("src"));
  await Promise.race([document.fonts.ready, timeout(5000)]);
  out.fonts = [...document.fonts].filter((f) => f.status === "error")
    .map((f) => f.family);

  const article = document.querySelector("article.bd-article") ||
    document.querySelector("main") || document.body;
  const where = (el) => {
    const section = el.closest("section[id]");
    return section ? "#" + section.id : "";
  };
  const squeeze = (t) => (t || "").replace(/\s+/g, " ").trim();
  const text = (el) => squeeze(el.textContent).slice(0, 60);
  // An element as an author would look for it: math by its TeX, a table by its caption.
  const tex = (el) => {
    try {
      const items = M.startup.document.getMathItemsWithin(el);
      return items.length ? items[0].math : null;
    } catch (e) { return null; }
  };
  const describe = (el) => {
    const math = el.closest(".math") || (el.matches("mjx-container") ? el : null);
    if (math) {
      const display = el.closest("div.math") || el.getAttribute("display") === "true";
      const number = math.closest("div.math")?.querySelector(".eqno")?.textContent
        .replace(/#/g, "").trim();
      return [(display ? "display math" : "inline math") + (number ? " " + number : ""),
        squeeze(tex(math) ?? text(el))];
    }
    const table = el.querySelector("table");
    if (table && el.matches(".pst-scrollable-table-container, .cell_output, .output")) {
      const caption = table.querySelector("caption");
      return ["table", caption ? text(caption) : text(el)];
    }
    let s = el.tagName.toLowerCase();
    if (el.id) s += "#" + el.id;
    const cls = [...el.classList].filter((c) => !/^(docutils|notranslate|container)$/.test(c));
    if (cls.length) s += "." + cls.slice(0, 3).join(".");
    return [s, text(el)];
  };

  // Math: every math element holds MathJax output; no MathJax error.
  out.math_elements = article.querySelectorAll(".math").length;
  out.mjx = article.querySelectorAll("mjx-container").length;
  out.unrendered = [...article.querySelectorAll(".math")]
    .filter((el) => !el.querySelector("mjx-container") && !el.closest("mjx-container"))
    .map((el) => text(el));
  // MathJax's own record: a TeX error (merror) or an undefined macro (shown in red).
  out.merrors = [];
  for (const item of (out.mathjax && M.startup.document ? M.startup.document.math : [])) {
    const problems = new Set();
    item.root.walkTree((node) => {
      if (node.isKind("merror")) {
        problems.add(node.attributes.get("data-mjx-error") || "TeX error");
      } else if (node.isKind("mtext") && node.attributes.get("mathcolor") === "red") {
        problems.add("undefined macro " + squeeze(node.childNodes.map((c) => c.text).join("")));
      }
    });
    for (const problem of problems) out.merrors.push(problem + ": " + squeeze(item.math));
  }

  // The text a reader sees, outside code and MathJax output, one string per block.
  const skip = "pre, code, kbd, samp, script, style, textarea, mjx-container, .math, " +
    ".cell_input";
  const blocks = new Map();
  const walker = document.createTreeWalker(article, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const parent = node.parentElement;
    if (!parent || parent.closest(skip)) continue;
    const block = parent.closest("p, li, td, th, dt, dd, caption, h1, h2, h3, h4, h5, h6, " +
      "figcaption, div") || article;
    blocks.set(block, (blocks.get(block) || "") + node.data);
  }
  out.texts = [...blocks.values()].filter((t) => /[$\\]/.test(t));

  // Width, at the current window. <details> are opened so that hidden content is measured
  // too; MathJax's assistive MathML is clipped to nothing but counts in scrollWidth, so it
  // is hidden while measuring. Theme margin content (.margin, .sidebar, .full-width) is
  // meant to leave the column.
  const closed = [...article.querySelectorAll("details:not([open])")];
  closed.forEach((d) => { d.open = true; });
  const hide = document.createElement("style");
  hide.textContent = "mjx-assistive-mml { display: none !important; }";
  document.head.appendChild(hide);
  const cs = getComputedStyle(article);
  const box = article.getBoundingClientRect();
  const left = box.left + parseFloat(cs.paddingLeft);
  const right = box.right - parseFloat(cs.paddingRight);
  out.column = Math.round(right - left);
  out.wide = [];
  const inside = (el) => {  // below an ancestor that scrolls or clips it
    for (let p = el.parentElement; p && p !== article; p = p.parentElement) {
      if (getComputedStyle(p).overflowX !== "visible") return true;
    }
    return false;
  };
  const over = (el) => {
    if (!el || el === article) return false;
    const r = el.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && (r.right > right + 1 || r.left < left - 1);
  };
  const skipped = "mjx-container *, mjx-assistive-mml, svg *, .margin, .sidebar, .full-width";
  for (const el of article.querySelectorAll("*")) {
    if (el.matches(skipped) || el.closest(".margin, .sidebar, .full-width")) continue;
    const style = getComputedStyle(el);
    if (style.display === "none" || style.visibility === "hidden") continue;
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    if (style.overflowX !== "visible" && el.scrollWidth > el.clientWidth + 1) {
      const [what, excerpt] = describe(el);
      const kind = /hidden|clip/.test(style.overflowX) ? "cut off" : "scrolls";
      out.wide.push({what, kind, where: where(el), text: excerpt.slice(0, 80),
        content: el.scrollWidth, box: el.clientWidth});
    }
    if (over(el) && !over(el.parentElement) && !inside(el)) {
      const [what, excerpt] = describe(el);
      out.wide.push({what, kind: "wider", where: where(el), text: excerpt.slice(0, 80),
        content: Math.round(r.width), box: out.column});
    }
  }
  hide.remove();
  closed.forEach((d) => { d.open = false; });
  const doc = document.scrollingElement || document.documentElement;
  out.page_scroll = doc.scrollWidth > window.innerWidth + 1 ? doc.scrollWidth : 0;
  out.height = Math.ceil(Math.max(doc.scrollHeight, document.body.scrollHeight));
  return out;
}
