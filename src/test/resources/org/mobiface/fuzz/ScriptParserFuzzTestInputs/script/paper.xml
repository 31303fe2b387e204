<speech>
  Your message has been sent.
  <joy>
    Thank you for using our service.
  </joy>
</speech>
