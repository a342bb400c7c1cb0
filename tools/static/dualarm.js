// The book's own script, loaded by every page (tools/book_pages.py). What the theme, myst-nb,
// Sphinx and ipywidgets write is left as it is, but for these repairs:
//
// * A table wider than the text on a narrow screen is stacked: each row a block, each cell a
//   line under its column's name (class dualarm-stacked, styled in dualarm.css), so that no
//   column lies beyond the edge of a phone's screen.
// * Accessible names: myst-nb's "Show code cell" toggles say what they show (their aria-label
//   "Toggle hidden content" hid their visible text from screen readers); an ipywidgets slider's
//   handle is named by the slider's description; the theme's chevron that opens a section of
//   the navigation is named after the section; a list of citations is not announced as a
//   list without items (Sphinx marks it role="list" around entries of another role).
// * The search page typesets the formulas in its results (tools/book_pages.py loads MathJax
//   there): a summary shows the formula, not its TeX.
(function () {
  "use strict";

  // ------------------------------------------------------------------ wide tables on phones
  function stackWideTables() {
    const tables = document.querySelectorAll("article.bd-article table");
    // all unstacked first, then each measured: a resize then finds what a fresh load finds,
    // whatever the tables measured before it had become
    for (const table of tables) table.classList.remove("dualarm-stacked");
    for (const table of tables) {
      const box = table.parentElement;
      const room = (box && box.clientWidth) || table.getBoundingClientRect().width;
      if (table.scrollWidth <= room + 1 && (!box || box.scrollWidth <= box.clientWidth + 1)) {
        continue;
      }
      const names = [...table.querySelectorAll("thead th")].map((th) => th.innerText.trim());
      for (const row of table.querySelectorAll("tbody tr")) {
        [...row.children].forEach((cell, k) => {
          if (names[k]) cell.dataset.label = names[k];
        });
      }
      table.classList.add("dualarm-stacked");
    }
  }

  // ------------------------------------------------------------------ accessible names
  function nameControls(root) {
    for (const summary of root.querySelectorAll('summary[aria-label="Toggle hidden content"]')) {
      summary.removeAttribute("aria-label"); // its visible text names it
    }
    for (const slider of root.querySelectorAll(".widget-slider, .jupyter-widget-slider")) {
      const label = slider.querySelector(".widget-label, .widget-label-basic");
      const text = label && label.innerText.trim();
      for (const handle of slider.querySelectorAll('[role="slider"]')) {
        if (text && !handle.getAttribute("aria-label")) handle.setAttribute("aria-label", text);
      }
    }
    // the theme's toggle of a section in the navigation shows only a chevron
    for (const summary of root.querySelectorAll("nav details > summary")) {
      if (summary.getAttribute("aria-label") || summary.innerText.trim()) continue;
      const link = summary.parentElement.previousElementSibling;
      const what = link ? link.innerText.trim() : "";
      summary.setAttribute("aria-label", what ? `Show or hide the pages of ${what}` : "Show or hide the pages");
    }
    for (const list of root.querySelectorAll('.citation-list[role="list"]')) {
      list.removeAttribute("role");
    }
  }

  // ------------------------------------------------------------------ formulas in search results
  // Each formula of a result's page becomes one private-use character before Sphinx cuts the
  // page's text to a summary (so no formula is cut in half), and is typeset afterwards.
  const FIRST = 0xe000;
  function patchSearch() {
    if (typeof Search === "undefined" || !Search.makeSearchSummary) return; // eslint-disable-line no-undef
    const S = Search; // eslint-disable-line no-undef
    const original = S.makeSearchSummary;
    S.makeSearchSummary = function (htmlText, keywords, anchor) {
      const doc = new DOMParser().parseFromString(htmlText, "text/html");
      const formulas = [];
      for (const el of doc.querySelectorAll(".math")) {
        if (formulas.length > 6000) break; // the private-use area's size
        for (const extra of el.querySelectorAll(".eqno, .headerlink")) extra.remove();
        formulas.push(el.textContent.trim()); // the TeX with its delimiters: \(..\), \[..\]
        el.replaceWith(doc.createTextNode(String.fromCharCode(FIRST + formulas.length - 1)));
      }
      const summary = original.call(this, doc.documentElement.outerHTML, keywords, anchor);
      if (!summary || !formulas.length) return summary;
      const text = summary.textContent;
      summary.textContent = "";
      let plain = "";
      for (const ch of text) {
        const k = ch.charCodeAt(0) - FIRST;
        if (k >= 0 && k < formulas.length) {
          summary.append(plain);
          plain = "";
          const span = document.createElement("span");
          span.className = "math notranslate nohighlight";
          span.textContent = formulas[k];
          summary.append(span);
        } else {
          plain += ch;
        }
      }
      summary.append(plain);
      const MJ = window.MathJax;
      if (MJ && MJ.startup && MJ.startup.promise) {
        MJ.startup.promise.then(() => MJ.typesetPromise([summary])).catch(() => {});
      }
      return summary;
    };
  }

  function ready() {
    nameControls(document);
    patchSearch();
    stackWideTables();
    window.addEventListener("resize", stackWideTables);
    // Formulas widen a table when MathJax has typeset them. MathJax loads after this script
    // (both are deferred), so its startup promise exists only once the page has loaded.
    const afterMath = () => {
      stackWideTables();
      const MJ = window.MathJax;
      if (MJ && MJ.startup && MJ.startup.promise) MJ.startup.promise.then(stackWideTables);
    };
    if (document.readyState === "complete") afterMath();
    else window.addEventListener("load", afterMath);
    // widgets render after the page has loaded: name their controls once a frame at most
    let queued = false;
    new MutationObserver(() => {
      if (queued) return;
      queued = true;
      requestAnimationFrame(() => {
        queued = false;
        nameControls(document);
      });
    }).observe(document.body, { childList: true, subtree: true });
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", ready);
  } else {
    ready();
  }
})();
