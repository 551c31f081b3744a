// The preview page's controls. The page declares `duration` (ms), `times` (the keyframes'
// morph times) and `plays` (the repeat count, or Infinity) before this script.
const animations = () => Array.from(document.querySelectorAll('.morph path')).flatMap(p => p.getAnimations());
const play = document.getElementById('play');
const scrub = document.getElementById('scrub');
const loop = document.getElementById('loop');
const frame = document.getElementById('frame');
let playing = true;
function show(x) {
  let k = 0;
  while (k + 1 < times.length && times[k + 1] <= x + 1e-9) k++;
  frame.textContent = 'keyframe ' + (k + 1) + ' of ' + times.length;
}
play.onclick = () => {
  playing = !playing;
  animations().forEach(a => playing ? a.play() : a.pause());
  play.textContent = playing ? 'Pause' : 'Play';
};
scrub.oninput = () => {
  playing = false;
  play.textContent = 'Play';
  const x = scrub.value / 1000;
  // The very end of the last play: at the duration itself a looping animation has begun its
  // next play and would show the first keyframe.
  animations().forEach(a => { a.pause(); a.currentTime = Math.min(x, 0.999999) * duration; });
  show(x);
};
loop.onchange = () => animations().forEach(a => {
  a.effect.updateTiming({ iterations: loop.checked ? Infinity : plays });
  if (playing) a.play();
});
loop.onchange();
function tick() {
  const a = animations()[0];
  if (a && playing) {
    const t = Number(a.currentTime) || 0;
    const x = a.playState === 'finished' ? 1 : (t % duration) / duration;
    scrub.value = Math.round(x * 1000);
    show(x);
  }
  requestAnimationFrame(tick);
}
requestAnimationFrame(tick);
