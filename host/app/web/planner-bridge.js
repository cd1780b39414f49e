/*
 * planner-bridge.js: window.planner for module panels (Chromium 87: ES2019 at most).
 *
 *   planner.ready          Promise, resolved once the host's channel is connected
 *   planner.call(m, args)  Promise of the command's result; rejects with Error(message)
 *   planner.onEvent(fn)    fn(event) for every module event; returns a function that unsubscribes
 *
 * Inside planner's QtWebEngine view it connects over qt.webChannelTransport; with
 * ?ws=ws://127.0.0.1:PORT in the page URL (planner --panel-server) over a WebSocket.
 */
(function () {
  'use strict';

  var listeners = [];

  function webSocketUrl() {
    var match = /[?&]ws=([^&#]+)/.exec(window.location.search);
    return match ? decodeURIComponent(match[1]) : null;
  }

  function dispatch(text) {
    var event;
    try {
      event = JSON.parse(text);
    } catch (e) {
      console.error('planner-bridge: an event that is not JSON:', text);
      return;
    }
    listeners.slice().forEach(function (fn) {
      try {
        fn(event);
      } catch (e) {
        console.error('planner-bridge: an event listener threw', e);
      }
    });
  }

  var ready = new Promise(function (resolve, reject) {
    function attach(channel) {
      var bridge = channel.objects.bridge;
      if (!bridge) {
        reject(new Error('planner-bridge: the host publishes no "bridge" object'));
        return;
      }
      bridge.event.connect(dispatch);
      resolve(bridge);
    }
    if (typeof QWebChannel !== 'function') {
      reject(new Error('planner-bridge: load ../../host/qwebchannel.js before planner-bridge.js'));
      return;
    }
    var url = webSocketUrl();
    if (url) {
      var socket = new WebSocket(url);
      socket.onopen = function () { new QWebChannel(socket, attach); };
      socket.onerror = function () { reject(new Error('planner-bridge: cannot connect to ' + url)); };
      socket.onclose = function () { console.warn('planner-bridge: the host closed the connection'); };
    } else if (window.qt && window.qt.webChannelTransport) {
      new QWebChannel(window.qt.webChannelTransport, attach);
    } else {
      reject(new Error('planner-bridge: no host (open the panel inside planner, or add ?ws=ws://127.0.0.1:PORT)'));
    }
  });
  // A panel opened without a host should say so once, not as an unhandled rejection.
  ready.catch(function (e) { console.error(e.message); });

  function call(method, args) {
    return ready.then(function (bridge) {
      return new Promise(function (resolve, reject) {
        bridge.call(String(method), JSON.stringify(args === undefined ? {} : args), function (replyText) {
          var reply;
          try {
            reply = JSON.parse(replyText);
          } catch (e) {
            reject(new Error('planner-bridge: the host replied with something that is not JSON'));
            return;
          }
          if (reply && reply.ok) resolve(reply.result);
          else reject(new Error(reply && reply.error ? String(reply.error) : method + ' failed'));
        });
      });
    });
  }

  function onEvent(fn) {
    if (typeof fn !== 'function') throw new TypeError('planner.onEvent needs a function');
    listeners.push(fn);
    return function () {
      var i = listeners.indexOf(fn);
      if (i >= 0) listeners.splice(i, 1);
    };
  }

  window.planner = { ready: ready, call: call, onEvent: onEvent };
})();
