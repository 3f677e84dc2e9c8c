// First script of the viewer page: every JavaScript error, console.error / console.warn, failed
// promise and request blocked by the page's Content-Security-Policy (the page must not touch the
// network) is listed in <pre id="okr-errors"> (shown on the page, read by the browser test).
(function () {
  'use strict';
  var box = document.getElementById('okr-errors');
  function record(kind, text) {
    box.hidden = false;
    box.textContent += kind + ': ' + text + '\n';
    var count = box.getAttribute('data-' + kind);
    box.setAttribute('data-' + kind, String((count ? parseInt(count, 10) : 0) + 1));
  }
  function join(args) {
    return Array.prototype.map.call(args, function (a) { return a && a.stack ? a.stack : String(a); }).join(' ');
  }
  window.addEventListener('error', function (e) {
    record('error', (e.message || 'error') + (e.filename ? ' (' + e.filename + ':' + e.lineno + ')' : ''));
  });
  window.addEventListener('unhandledrejection', function (e) { record('error', 'unhandled rejection: ' + e.reason); });
  document.addEventListener('securitypolicyviolation', function (e) {
    record('error', 'blocked by the page policy (no network): ' + e.blockedURI + ' (' + e.violatedDirective + ')');
  });
  var consoleError = console.error, consoleWarn = console.warn;
  console.error = function () { record('error', join(arguments)); consoleError.apply(console, arguments); };
  console.warn = function () { record('warning', join(arguments)); consoleWarn.apply(console, arguments); };
})();
