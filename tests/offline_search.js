// Run on the search page by tests/offline_check.py: waits for the results, returns their count.
async () => {
  const deadline = Date.now() + 10000;
  while (Date.now() < deadline) {
    const results = document.querySelectorAll("#search-results li");
    const status = document.querySelector("#search-results p.search-summary, #search-results > p");
    if (results.length || (status && /found|did not match/i.test(status.textContent))) {
      return {results: results.length, status: status ? status.textContent.trim() : ""};
    }
    await new Promise((r) => setTimeout(r, 50));
  }
  return {results: 0, status: "timed out"};
}
