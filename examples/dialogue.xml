<?xml version="1.0" encoding="UTF-8"?>
<!-- A long dialogue in all six emotions, at full and half intensity and nested, dense in the
     lip contacts a viewer checks: b, m, p (lips closed) and f, v (lower lip on the upper teeth).
     `mobiface bench contacts` measures the lips on it (docs/animation.md). -->
<speech>
  Good morning. My name is Pam, and I will be your pilot for this evening's flight.
  <joy>Bob's big map of five vivid fjords made me very happy.</joy>
  <joy intensity="0.5">Maybe we can have a picnic by the pier before the movie.</joy>
  <break time="300ms"/>
  <sadness>My brave puppy passed away in February, before the spring.</sadness>
  <sadness intensity="0.5">I miss him every morning when my phone beeps at five.</sadness>
  <break strength="medium"/>
  <anger>Stop pushing me, Bob! Move your bike off my path, please.</anger>
  <anger intensity="0.5">Frankly, I have far better things to do than fight about a fence.</anger>
  <break strength="weak"/>
  <fear>Something moved behind the barn. Please, be very quiet.</fear>
  <fear intensity="0.5">Maybe it was a bat, or a brown bear from the forest.</fear>
  <break strength="strong"/>
  <surprise>Wow, a box of fifty puppies for me? Unbelievable!</surprise>
  <surprise intensity="0.5">Bob bought Mum a vase of violets from the market.</surprise>
  <break strength="weak"/>
  <disgust>Bleh, my bread is full of mould, and the milk went off.</disgust>
  <disgust intensity="0.5">The bathroom by the boiler smells of moldy fish.</disgust>
  <break strength="medium"/>
  <surprise intensity="0.8">
    Before the big party,
    <fear intensity="0.7">a vampire bat flew past my face,</fear>
    <joy>but my mother brought me a fabulous muffin,</joy>
    <disgust intensity="0.6">which was full of peppery fish paste.</disgust>
  </surprise>
  <break strength="weak"/>
  <sadness intensity="0.7">Bye for now, my friend. Be brave, be well.</sadness>
</speech>
