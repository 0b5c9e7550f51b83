document.body.textContent = 'lab';
